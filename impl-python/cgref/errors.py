"""The closed list of error codes (spec/numerics.md#errors)."""

from __future__ import annotations

CODES = ("invalid_argument", "out_of_range", "degenerate", "malformed")


class CgError(Exception):
    """An error the spec defines: `code` is one of CODES, `detail` a malformed sub-code."""

    def __init__(self, code: str, message: str, detail: str | None = None):
        assert code in CODES, code
        super().__init__(message)
        self.code = code
        self.message = message
        self.detail = detail


def invalid(message: str) -> CgError:
    return CgError("invalid_argument", message)


def out_of_range(message: str) -> CgError:
    return CgError("out_of_range", message)


def degenerate(message: str) -> CgError:
    return CgError("degenerate", message)
