"""The numbers area's vector files, cases/numbers/: the hand vectors of number tokens in
arguments (hand_numbers.py), sent to the implementation exactly as written."""

from __future__ import annotations

from ..catalogue import catalogue
from .common import CaseFile, used_notes
from .hand_numbers import CASE_FILES, NOTES


def case_files() -> list[CaseFile]:
    """Every numbers file (hand cases only)."""
    return [CaseFile(relpath, op, catalogue().ops[op].spec, used_notes(NOTES, cases), cases)
            for relpath, op, cases in CASE_FILES]
