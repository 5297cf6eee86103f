"""The issue's "done when", end to end through the `cgspec` command (also `make grade-demo`):
a C++ starter kit scaffolded, built and graded (score 0, every op explained as unsupported),
the three references graded (full scores), a deliberately broken program graded (a partial
score with diffs) — each in Gradescope, PrairieLearn, JUnit and CSV."""

from cgspec.grade import demo
from gradehelpers import slow


@slow
def test_grade_demo(tmp_path, capsys):
    rc = demo.main([str(tmp_path / "demo")])
    out = capsys.readouterr().out
    assert rc == 0, out[-6000:]
    assert "grade demo: every check passed" in out
    for name in ("gradescope.json", "prairielearn.json", "junit.xml", "grade.csv"):
        for folder in ("grade-cpp-kit", "grade-python", "grade-cpp", "grade-rust", "grade-broken"):
            assert (tmp_path / "demo" / folder / name).is_file()
