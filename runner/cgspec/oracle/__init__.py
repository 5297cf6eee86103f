"""Independent oracles: exact rational (fractions.Fraction) or mpmath computations that share
no code with any reference implementation. Vector generators take expected values from here.

Every area module defines `SPEC_OPS` (the ops it covers) and the one entry point
`spec_call(op, args) -> ("result", value) | ("error", code)`: what a conforming
implementation replies, computed independently. `spec_call` below dispatches to it, so
`cgspec fuzz` gives a shrunk regression its expected value for every op.
"""

from __future__ import annotations

import importlib
from typing import Any, Optional

class SpecError(Exception):
    """An error reply the spec requires; `code` is one of spec/numerics.md#errors."""

    def __init__(self, code: str, message: str = ""):
        super().__init__(f"{code}: {message}")
        self.code = code
        self.message = message


AREA_MODULES = {"clip": "clip", "bump": "bump", "texture": "texture", "uv": "texture", "ppm": "ppm",
                "render": "render"}


def spec_call(op: str, args: Any) -> Optional[tuple[str, Any]]:
    """The oracle's answer for op, or None where no oracle covers it."""
    name = AREA_MODULES.get(op.split(".", 1)[0])
    if name is None:
        return None
    module = importlib.import_module(f"{__name__}.{name}")
    if op not in module.SPEC_OPS:
        return None
    return module.spec_call(op, args)
