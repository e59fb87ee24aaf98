"""What a command says of plugins it could not load: one warning line each, on stderr,
once its tree has loaded without them (a tree that needed one is refused with the reason
instead; `franklin nodes` lists them too)."""

from __future__ import annotations

import sys
from typing import IO


def warn_unloaded(stream: IO[str] | None = None) -> None:
    from franklin_bt.bt.registry import broken
    from franklin_bt.core.config import plugin_sections

    out = stream or sys.stderr
    for plugin in broken():
        print(f"franklin: warning: {plugin.line()}", file=out)
    for section in plugin_sections():
        if section.problem:
            print(f"franklin: warning: config section {section.name!r} of plugin "
                  f"{section.package} is not loaded: {section.problem}", file=out)
