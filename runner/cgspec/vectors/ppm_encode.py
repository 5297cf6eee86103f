"""cases/ppm/encode.json, written with the ppm area (`python -m cgspec.vectors ppm`).

Hand cases (hand_ppm_encode.py) first, then oracle cases: random colour images (fixed
seed) whose expected file is written by this module's own encoder from the rules of
spec/ppm.md#encode, and accepted only if three independent readers give the image back:
netpbm's `pamfile` (the header), `ppmtoppm` (its output decoded), Pillow (maxval 255, the
only depth it reads unscaled) and cgspec.oracle.ppm.decode. `check_readers` is also what
runner/tests/test_vectors_ppm_encode.py runs on the hand cases.
"""

from __future__ import annotations

import base64
import io
import random
import shutil
import subprocess
from typing import Any

from ..oracle import ppm as oracle_ppm
from . import hand_ppm_encode
from .common import CaseFile

NOTES = {
    "raw": "P6: the three-line header, then the samples as bytes.",
    "plain": "P3: decimal tokens separated by single spaces or LF.",
    "sixteen-bit": "maxval above 255: two bytes per sample, most significant first.",
    "line-length": "P3 lines are at most 70 bytes (ppm(5)); where the encoder breaks a line is pinned.",
    "errors": "An image ppm.encode cannot write, and its error code.",
    "readers": "Oracle case: a random image; netpbm (pamfile, ppmtoppm), Pillow and the oracle decoder read the file back to it.",
}

SEED = 4242


def write(image: dict[str, Any], fmt: str) -> bytes:
    """The file of spec/ppm.md#encode, written from the spec's rules."""
    head = f"{fmt}\n{image['width']} {image['height']}\n{image['maxval']}\n".encode()
    px = image["pixels"]
    if fmt == "P6":
        width = 1 if image["maxval"] < 256 else 2
        return head + b"".join(s.to_bytes(width, "big") for s in px)
    lines, cur = [], ""
    for s in map(str, px):
        if cur and len(cur) + 1 + len(s) > 70:
            lines.append(cur)
            cur = s
        else:
            cur = f"{cur} {s}" if cur else s
    lines.append(cur)
    return head + "".join(line + "\n" for line in lines).encode()


def check_readers(image: dict[str, Any], data: bytes) -> None:
    """netpbm, Pillow and the oracle decoder read `data` back to `image` (AssertionError otherwise)."""
    want = {k: image[k] for k in ("width", "height", "channels", "maxval", "pixels")}
    assert oracle_ppm.decode(data) == want, "cgspec.oracle.ppm"
    if shutil.which("pamfile"):
        info = subprocess.run(["pamfile"], input=data, capture_output=True, check=True).stdout.decode()
        kind = "raw" if data[:2] == b"P6" else "plain"
        assert f"PPM {kind}, {image['width']} by {image['height']}  maxval {image['maxval']}" in info, info
        raw = subprocess.run(["ppmtoppm"], input=data, capture_output=True, check=True).stdout
        assert oracle_ppm.decode(raw) == want, "ppmtoppm"
    if image["maxval"] == 255:
        from PIL import Image
        with Image.open(io.BytesIO(data)) as im:
            assert im.mode == "RGB" and im.size == (image["width"], image["height"])
            got = list(im.tobytes())
        assert got == image["pixels"], "Pillow"


def oracle_cases() -> list[dict[str, Any]]:
    r = random.Random(SEED)
    out = []
    for k in range(16):
        w, h = r.randint(1, 9), r.randint(1, 5)
        maxval = r.choice([255, 255, 1, 17, 1000, 65535])
        image = {"width": w, "height": h, "channels": 3, "maxval": maxval,
                 "pixels": [r.randint(0, maxval) for _ in range(w * h * 3)]}
        for fmt in ("P6", "P3"):
            data = write(image, fmt)
            check_readers(image, data)
            out.append({"id": f"encode/random-{k:02d}-{fmt.lower()}", "description":
                        f"A random {w} x {h} image, maxval {maxval}, as {fmt}.", "flags": ["readers"],
                        "provenance": "oracle",
                        "oracle": "cgspec.vectors.ppm_encode.write, read back by netpbm pamfile/ppmtoppm, Pillow, cgspec.oracle.ppm",
                        "args": {"image": image, "format": fmt},
                        "expect": base64.b64encode(data).decode("ascii")})
    return out


def case_file() -> CaseFile:
    """cases/ppm/encode.json, hand cases first (part of the ppm area's files)."""
    return CaseFile("ppm/encode.json", "ppm.encode", "spec/ppm.md#encode", NOTES,
                    hand_ppm_encode.ALL + oracle_cases())
