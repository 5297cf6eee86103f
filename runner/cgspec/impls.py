"""The three reference implementations by name, and LABEL=COMMAND for any other."""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional

from .paths import ROOT


@dataclass
class Implementation:
    """A program that speaks protocol v1: how to start it."""

    label: str
    command: Any                        # a shell string or an argv list
    cwd: Optional[str] = None
    env: Optional[dict[str, str]] = None
    preexec_fn: Optional[Callable[[], None]] = None


BUILT = {
    "cpp": ROOT / "build" / "cpp" / "cgref-driver",
    "rust": ROOT / "impl-rust" / "target" / "release" / "cgref-driver",
}
NAMES = ("python", "cpp", "rust")


def reference(name: str) -> Implementation:
    if name == "python":
        return Implementation("python", [sys.executable, "-m", "cgref.driver"])
    path = BUILT[name]
    if not path.exists():
        raise FileNotFoundError(f"the {name} driver is not built ({path}); run `make build`")
    return Implementation(name, [str(path)])


def parse_impl(spec: str) -> Implementation:
    """`python` / `cpp` / `rust`, or `LABEL=COMMAND` (run with sh -c)."""
    if "=" in spec:
        label, command = spec.split("=", 1)
        if not label:
            raise ValueError(f"--impl {spec!r}: the label before '=' is empty")
        return Implementation(label, command)
    if spec not in NAMES:
        raise ValueError(f"--impl {spec!r}: not one of {', '.join(NAMES)} and not LABEL=COMMAND")
    return reference(spec)


def available_references() -> list[Implementation]:
    out = [reference("python")]
    out += [reference(n) for n in ("cpp", "rust") if Path(BUILT[n]).exists()]
    return out
