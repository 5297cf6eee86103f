"""Protocol bindings of the bump ops (spec/ops/bump.json)."""

from __future__ import annotations

OPS: dict = {}
