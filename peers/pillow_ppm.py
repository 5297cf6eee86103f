"""Pillow's PPM/PGM reader as a cgspec implementation of ppm.decode: Image.open + load, the
samples from getdata(). Pillow does not report the file's maxval: maxval is given as the
range of the mode Pillow decoded to (255 for L and RGB, 65535 for I;16 / I), which is what
the library makes of the file. Any exception from Pillow is answered malformed."""

import base64
import binascii
import io
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))

import PIL  # noqa: E402
from PIL import Image  # noqa: E402

from protocol import PeerError, serve  # noqa: E402

RANGE = {"1": 1, "L": 255, "RGB": 255, "I;16": 65535, "I;16B": 65535, "I": 65535}


def decode(args):
    data = args.get("data")
    if not isinstance(data, str):
        raise PeerError("invalid_argument", "data: a base64 string")
    try:
        raw = base64.b64decode(data, validate=True)
    except binascii.Error as e:
        raise PeerError("invalid_argument", f"base64: {e}") from None
    try:
        im = Image.open(io.BytesIO(raw), formats=["PPM"])
        im.load()
    except Exception as e:  # noqa: BLE001 - Pillow's way of saying no
        raise PeerError("malformed", f"{type(e).__name__}: {e}") from None
    channels = len(im.getbands())
    pixels = [s for px in im.getdata() for s in (px if isinstance(px, tuple) else (px,))]
    return {"width": im.width, "height": im.height, "channels": channels,
            "maxval": RANGE.get(im.mode, 255), "pixels": pixels}


if __name__ == "__main__":
    sys.exit(serve("Pillow PpmImagePlugin", PIL.__version__, {"ppm.decode": decode}))
