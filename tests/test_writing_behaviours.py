"""docs/writing-behaviours.md says what is true: each of its code excerpts stands in the
example plugin as written, and each of its shell blocks runs, with the plugin installed
beside franklin_bt as pip would install it (a dist-info folder with its entry points)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
GUIDE = ROOT / "docs" / "writing-behaviours.md"
EXAMPLE = ROOT / "examples" / "franklin_spin"
_BLOCK = re.compile(r"^```(\w+)\n(.*?)^```", re.M | re.S)


def blocks(language: str) -> list[str]:
    return [body for lang, body in _BLOCK.findall(GUIDE.read_text()) if lang == language]


def example_files(suffixes: tuple[str, ...]) -> dict[Path, str]:
    return {p: p.read_text() for p in EXAMPLE.rglob("*") if p.suffix in suffixes
            and "__pycache__" not in p.parts}


@pytest.mark.parametrize(("language", "suffixes"), [
    ("python", (".py",)), ("yaml", (".yaml",)), ("toml", (".toml",))])
def test_every_excerpt_of_the_guide_stands_in_the_example_as_written(language, suffixes):
    files = example_files(suffixes)
    excerpts = blocks(language)
    assert excerpts
    for excerpt in excerpts:
        assert any(excerpt in text for text in files.values()), excerpt


def installed_like_pip(site: Path) -> None:
    """The example's metadata and entry points, from its own pyproject.toml."""
    project = tomllib.loads((EXAMPLE / "pyproject.toml").read_text())["project"]
    info = site / f"{project['name'].replace('-', '_')}-{project['version']}.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {project['name']}\n"
                                   f"Version: {project['version']}\n")
    (info / "entry_points.txt").write_text("".join(
        f"[{group}]\n" + "".join(f"{name} = {value}\n" for name, value in points.items()) + "\n"
        for group, points in project["entry-points"].items()))


@pytest.mark.slow
def test_every_shell_block_of_the_guide_runs(tmp_path):
    site = tmp_path / "site"
    installed_like_pip(site)
    work = tmp_path / "work"
    work.mkdir()
    (work / "examples").symlink_to(ROOT / "examples")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(site), str(EXAMPLE)]),
           "PATH": os.pathsep.join([str(Path(sys.executable).parent), os.environ["PATH"]]),
           "PYTHONDONTWRITEBYTECODE": "1"}
    for block in blocks("bash"):
        # pip's part is done above: the same metadata, without a build.
        script = "\n".join(line for line in block.splitlines()
                           if not line.startswith("pip install"))
        script = script.replace("python -m pytest", "python -m pytest -p no:cacheprovider")
        done = subprocess.run(["bash", "-eo", "pipefail", "-c", script], cwd=work, env=env,
                              capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, (block, done.stdout[-2000:], done.stderr[-2000:])
    assert (work / "out" / "spin_then_park.svg").stat().st_size > 1000
    assert '"parked": true' in (work / "out" / "spin" / "result.json").read_text()
