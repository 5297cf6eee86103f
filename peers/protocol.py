"""The protocol v1 loop for the peer adapters (spec/protocol.md): hello, calls, bye.

An adapter is a dict op -> function(args) -> JSON value; a function raises PeerError(code)
when the library refuses the input, or Unsupported when the input is outside what the
library can be asked at all (a non-integer coordinate for an integer API). Standard library
only: the adapters run in their own venv (build/peers/venv) with just the library they call.
"""

from __future__ import annotations

import json
import math
import sys
from typing import Any, Callable

NONFINITE = {"NaN": math.nan, "Infinity": math.inf, "-Infinity": -math.inf}


class PeerError(Exception):
    def __init__(self, code: str, message: str = "", detail: str | None = None):
        super().__init__(message or code)
        self.code, self.detail = code, detail


class Unsupported(Exception):
    pass


def number(v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float, str)) or (isinstance(v, str) and v not in NONFINITE):
        raise PeerError("invalid_argument", f"not a number: {v!r}")
    return NONFINITE[v] if isinstance(v, str) else float(v)


def point(v: Any) -> tuple[float, float]:
    if not isinstance(v, list) or len(v) != 2:
        raise PeerError("invalid_argument", "a point is two numbers")
    return number(v[0]), number(v[1])


def window(v: Any) -> tuple[float, float, float, float]:
    if not isinstance(v, dict) or any(k not in v for k in ("xmin", "ymin", "xmax", "ymax")):
        raise PeerError("invalid_argument", "a window is {xmin, ymin, xmax, ymax}")
    return tuple(number(v[k]) for k in ("xmin", "ymin", "xmax", "ymax"))  # type: ignore[return-value]


def encode(v: Any) -> Any:
    if isinstance(v, float) and not math.isfinite(v):
        return "NaN" if math.isnan(v) else ("Infinity" if v > 0 else "-Infinity")
    if isinstance(v, (list, tuple)):
        return [encode(x) for x in v]
    if isinstance(v, dict):
        return {k: encode(x) for k, x in v.items()}
    return v


def serve(name: str, version: str, ops: dict[str, Callable[[dict], Any]]) -> int:
    def send(msg: dict) -> None:
        sys.stdout.write(json.dumps(msg, allow_nan=False) + "\n")
        sys.stdout.flush()

    for line in sys.stdin:
        msg = json.loads(line)
        kind = msg.get("type")
        if kind == "hello":
            send({"type": "hello", "protocol": 1, "name": name, "version": version, "ops": sorted(ops)})
        elif kind == "bye":
            return 0
        elif kind == "call":
            cid, op, args = msg["id"], msg["op"], msg.get("args") or {}
            try:
                send({"type": "result", "id": cid, "value": encode(ops[op](args))})
            except PeerError as e:
                reply = {"type": "error", "id": cid, "code": e.code, "message": str(e)}
                if e.detail:
                    reply["detail"] = e.detail
                send(reply)
            except Unsupported as e:
                send({"type": "unsupported", "id": cid, "message": str(e)})
            except Exception as e:  # noqa: BLE001 - what the library raised on this input, reported as such
                send({"type": "error", "id": cid, "code": "invalid_argument",
                      "message": f"the library raised {type(e).__name__}: {e}"})
    return 0
