"""How much of the CPU the host took away while a benchmark ran.

On a virtual machine the hypervisor may run other guests on our cores ("steal" time in
/proc/stat); wall-time figures are then slower than the code. The benchmark prints the
stolen share beside its wall time so the two can be told apart.
"""

from __future__ import annotations

from pathlib import Path

PROC_STAT = Path("/proc/stat")
STEAL_FIELD = 7  # user nice system idle iowait irq softirq steal ...


def cpu_ticks() -> tuple[int, int] | None:
    """(steal, total) jiffies of all cores since boot; None where /proc/stat is absent."""
    try:
        first = PROC_STAT.read_text().splitlines()[0].split()
    except (OSError, IndexError):
        return None
    if first[0] != "cpu" or len(first) <= STEAL_FIELD + 1:
        return None
    values = [int(v) for v in first[1:STEAL_FIELD + 2]]
    return values[STEAL_FIELD], sum(values)


def stolen_share(before: tuple[int, int] | None, after: tuple[int, int] | None) -> float | None:
    """The share of CPU time the host took between two readings."""
    if before is None or after is None or after[1] <= before[1]:
        return None
    return (after[0] - before[0]) / (after[1] - before[1])
