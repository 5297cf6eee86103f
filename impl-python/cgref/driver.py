"""The driver's entry point, `python -m cgref.driver`: protocol v1 on stdin/stdout (cgref.protocol)."""

from __future__ import annotations

import sys

from .protocol import serve


def main() -> int:
    return serve(sys.stdin, sys.stdout)


if __name__ == "__main__":
    raise SystemExit(main())
