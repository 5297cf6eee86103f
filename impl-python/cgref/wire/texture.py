"""Protocol bindings of the texture ops (spec/ops/texture.json)."""

from __future__ import annotations

OPS: dict = {}
