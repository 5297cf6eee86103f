"""Protocol v1 (spec/protocol.md): JSON Lines on stdin/stdout, one reply per call, in order."""

from __future__ import annotations

import json
from typing import Any, TextIO

from . import __version__
from .errors import CgError
from .wire import OPS, call


def reply(msg: dict[str, Any], out: TextIO) -> None:
    out.write(json.dumps(msg, allow_nan=False, separators=(",", ":")) + "\n")
    out.flush()


def answer(msg: dict[str, Any]) -> dict[str, Any]:
    """The reply to one call message."""
    cid = msg.get("id")
    op = msg.get("op")
    if op not in OPS:
        return {"type": "unsupported", "id": cid}
    try:
        return {"type": "result", "id": cid, "value": call(op, msg.get("args"))}
    except CgError as e:
        err = {"type": "error", "id": cid, "code": e.code, "message": e.message}
        if e.detail is not None:
            err["detail"] = e.detail
        return err


def serve(inp: TextIO, out: TextIO) -> int:
    for line in inp:
        if not line.strip():
            continue
        msg = json.loads(line)
        kind = msg.get("type")
        if kind == "hello":
            reply({"type": "hello", "protocol": 1, "name": "cgref-python", "language": "python",
                   "version": __version__, "ops": sorted(OPS)}, out)
        elif kind == "call":
            reply(answer(msg), out)
        elif kind == "bye":
            break
    return 0
