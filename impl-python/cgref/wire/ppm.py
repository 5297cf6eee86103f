"""Protocol bindings of the ppm ops (spec/ops/ppm.json)."""

from __future__ import annotations

OPS: dict = {}
