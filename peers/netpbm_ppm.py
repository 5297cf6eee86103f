"""netpbm as a cgspec implementation of ppm.decode: `pamfile` identifies the file (a failure
is malformed, with its message), `pamtopnm -plain` writes the samples as text, which this
adapter reads back (P2: channels 1, P3: channels 3). The programs' own parser decides; note
that netpbm reads a stream of images, so bytes after the first raster are read as a second
image (and usually fail as one)."""

import base64
import binascii
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(__file__))

from protocol import PeerError, serve  # noqa: E402


def run(argv, raw):
    r = subprocess.run(argv, input=raw, capture_output=True, timeout=20)
    if r.returncode != 0:
        raise PeerError("malformed", f"{argv[0]}: {r.stderr.decode(errors='replace').strip()[:300]}")
    return r.stdout


def decode(args):
    data = args.get("data")
    if not isinstance(data, str):
        raise PeerError("invalid_argument", "data: a base64 string")
    try:
        raw = base64.b64decode(data, validate=True)
    except binascii.Error as e:
        raise PeerError("invalid_argument", f"base64: {e}") from None
    run(["pamfile"], raw)
    tokens = run(["pamtopnm", "-plain"], raw).split()
    magic, width, height, maxval = tokens[0].decode(), *map(int, tokens[1:4])
    if magic not in ("P2", "P3"):
        raise PeerError("malformed", f"pamtopnm wrote {magic}, not a PGM or PPM")
    return {"width": width, "height": height, "channels": 1 if magic == "P2" else 3, "maxval": maxval,
            "pixels": [int(t) for t in tokens[4:]]}


def version():
    r = subprocess.run(["pamfile", "--version"], capture_output=True, text=True)
    line = next((l for l in (r.stderr + r.stdout).splitlines() if "Netpbm" in l or "netpbm" in l), "netpbm")
    return line.strip()


if __name__ == "__main__":
    sys.exit(serve("netpbm pamfile + pamtopnm", version(), {"ppm.decode": decode}))
