"""cgspec grade: rubrics, scores, grading-platform formats, the sandbox, starter kits, HTML reports."""
