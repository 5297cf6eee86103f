"""The vectors in each language's own test runner: the files a starter kit gets for it.

python: test_vectors.py (pytest, through cgspec.pytest, in-process).
cpp: tests/vectors.cpp (GoogleTest through cgspec/gtest.h, built when find_package(cgref) succeeds).
"""

from __future__ import annotations

from pathlib import Path

TEMPLATES = Path(__file__).parent / "grade" / "templates"
NATIVE = {"python": {"test_vectors.py": "python/test_vectors.py"},
          "cpp": {"tests/vectors.cpp": "cpp/tests/vectors.cpp"}}


def native_test_files(lang: str) -> dict[str, str]:
    return {rel: (TEMPLATES / src).read_text(encoding="utf-8") for rel, src in NATIVE.get(lang, {}).items()}
