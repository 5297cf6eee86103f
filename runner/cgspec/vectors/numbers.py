"""Writes cases/numbers/: the hand vectors of number tokens in arguments (hand_numbers.py)."""

from __future__ import annotations

from ..catalogue import catalogue
from .common import write_case_file
from .hand_numbers import CASE_FILES, NOTES


def main() -> None:
    for relpath, op, cases in CASE_FILES:
        used = {f for c in cases for f in c.get("flags", [])}
        path = write_case_file(relpath, op, catalogue().ops[op].spec, {k: v for k, v in NOTES.items() if k in used}, cases)
        print(f"wrote {path} ({len(cases)} cases)")


if __name__ == "__main__":
    main()
