"""Hand-worked vectors for `ppm.encode` (spec/ppm.md#encode): the expected file bytes are
typed in below from the pseudo-code; only their base64 (the transport) is computed.
runner/tests/test_vectors_ppm_encode.py checks each against netpbm, Pillow and the
independent decoder (cgspec.oracle.ppm)."""

from __future__ import annotations

from typing import Any

from . import common
from .hand_ppm import b64


def img(width: int, height: int, maxval: int, pixels: list[int], channels: int = 3) -> dict[str, Any]:
    return {"width": width, "height": height, "channels": channels, "maxval": maxval, "pixels": pixels}


def enc(name: str, description: str, flags: list[str], image: dict[str, Any], fmt: str, *,
        data: bytes | None = None, error: str | None = None) -> dict[str, Any]:
    args = {"image": image, "format": fmt}
    if error:
        return common.hand(f"encode/{name}", description, flags, args, error=error)
    return common.hand(f"encode/{name}", description, flags, args, expect=b64(data))


ALL = [
    enc("p6-two-pixels", "P6, 2 x 1, maxval 255: the header 'P6\\n2 1\\n255\\n' then one byte per sample.",
        ["raw"], img(2, 1, 255, [255, 0, 0, 0, 128, 255]), "P6",
        data=b"P6\n2 1\n255\n\xff\x00\x00\x00\x80\xff"),
    enc("p3-two-pixels", "P3, the same image: the six tokens separated by single spaces, one final LF.",
        ["plain"], img(2, 1, 255, [255, 0, 0, 0, 128, 255]), "P3",
        data=b"P3\n2 1\n255\n255 0 0 0 128 255\n"),
    enc("p6-sixteen-bit", "maxval 65535: two bytes per sample, most significant first: 256 -> 01 00, "
        "65535 -> FF FF, 1 -> 00 01.", ["raw", "sixteen-bit"], img(1, 1, 65535, [256, 65535, 1]), "P6",
        data=b"P6\n1 1\n65535\n\x01\x00\xff\xff\x00\x01"),
    enc("p6-maxval-255-boundary", "maxval 255 is the last one-byte maxval (spec/ppm.md#raw-raster: < 256).",
        ["raw"], img(1, 1, 255, [1, 2, 3]), "P6", data=b"P6\n1 1\n255\n\x01\x02\x03"),
    enc("p6-maxval-256", "maxval 256 takes two bytes per sample.", ["raw", "sixteen-bit"],
        img(1, 1, 256, [256, 0, 1]), "P6", data=b"P6\n1 1\n256\n\x01\x00\x00\x00\x00\x01"),
    enc("p3-line-wrap", "24 tokens '255' (3 bytes): after 17 tokens a line is 17 * 3 + 16 = 67 bytes, "
        "one more would make 71 > 70, so LF; the last 7 tokens fill the second line.", ["plain", "line-length"],
        img(8, 1, 255, [255] * 24), "P3",
        data=b"P3\n8 1\n255\n" + b" ".join([b"255"] * 17) + b"\n" + b" ".join([b"255"] * 7) + b"\n"),
    enc("p3-exactly-70", "23 tokens '10' and one '9': 23 * 2 + 22 = 68 bytes, + ' 9' = 70, which is allowed "
        "(at most 70); the next ' 10' would make 73, so LF, and the last three tokens make the second line.",
        ["plain", "line-length"], img(9, 1, 10, [10] * 23 + [9] + [10] * 3), "P3",
        data=b"P3\n9 1\n10\n" + b" ".join([b"10"] * 23) + b" 9\n10 10 10\n"),
    enc("gray-image", "channels 1: ppm.encode writes colour images only.", ["errors"],
        img(1, 1, 255, [7], channels=1), "P6", error="invalid_argument"),
    enc("unknown-format", "P5 is not a format of ppm.encode.", ["errors"], img(1, 1, 255, [1, 2, 3]), "P5",
        error="invalid_argument"),
    enc("empty-image", "a 0 x 0 image has no PPM file (netpbm rejects a zero width).", ["errors"],
        img(0, 0, 255, []), "P6", error="invalid_argument"),
    enc("sample-above-maxval", "a sample above maxval: not a valid image (spec/texture.md#sample).", ["errors"],
        img(1, 1, 9, [10, 0, 0]), "P3", error="invalid_argument"),
    enc("wrong-pixel-count", "width * height * channels must be the number of samples.", ["errors"],
        img(2, 1, 255, [1, 2, 3]), "P6", error="invalid_argument"),
]
