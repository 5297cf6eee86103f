"""Protocol bindings of the ppm ops (spec/ops/ppm.json)."""

from __future__ import annotations

import base64
import binascii
from typing import Any

from .. import ppm
from ..errors import invalid
from .codec import arg, enum, image


def as_base64(v: Any, what: str) -> bytes:
    """Canonical standard base64 (spec/ppm.md#base64), else invalid_argument."""
    if not isinstance(v, str):
        raise invalid(f"{what} must be a base64 string")
    try:
        raw = base64.b64decode(v, validate=True)
    except (binascii.Error, ValueError):
        raise invalid(f"{what} is not standard padded base64") from None
    # b64decode accepts unused non-zero bits before the padding (QR== for QQ==): re-encoding
    # gives the input back exactly when it is canonical.
    if base64.b64encode(raw).decode("ascii") != v:
        raise invalid(f"{what} is not canonical base64")
    return raw


OPS = {
    "ppm.decode": lambda a: ppm.decode_ppm(as_base64(arg(a, "data"), "data")),
    "ppm.encode": lambda a: base64.b64encode(
        ppm.encode_ppm(image(a, "image"), enum(a, "format", ppm.FORMATS))).decode("ascii"),
}
