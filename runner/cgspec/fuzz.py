"""`cgspec fuzz`: differential fuzzing of every op across implementations (hypothesis).

Every generated input goes to every implementation through the protocol; the answers are
compared with the catalogue's comparators. Implementations that answer `unsupported`
abstain. A disagreement, a crash, a hang, a protocol error or a non-finite result is
shrunk by hypothesis to a minimal input and written as a regression vector, with the
expected value taken from the independent oracle (never from an implementation); where
no oracle covers the op, the shrunk input and every answer are written under
results/fuzz/ for a person to decide.
"""

from __future__ import annotations

import hashlib
import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from hypothesis import HealthCheck, Phase, given, seed as hseed, settings
from hypothesis.errors import Unsatisfiable

from . import oracle
from .cases import load_file
from .catalogue import catalogue
from .client import Answer, Client
from .compare import compare
from .paths import CASES, ROOT
from .strategies import NONFINITE, args_for

PROFILES = {"ci": 300, "long": 20000}


class Disagreement(Exception):
    def __init__(self, problem: str, args: dict[str, Any], answers: dict[str, Answer]):
        super().__init__(problem)
        self.problem = problem
        self.call_args = args      # not `args`: Exception.args is a tuple
        self.answers = answers


@dataclass
class OpFuzz:
    op: str
    nonfinite: bool
    examples: int = 0
    seconds: float = 0.0
    problem: Optional[str] = None
    args: Optional[dict[str, Any]] = None
    answers: dict[str, str] = field(default_factory=dict)
    written: Optional[str] = None
    compared: int = 0            # examples where at least two implementations answered
    results: int = 0             # examples answered with a result (not an error): the strategy's reach

    @property
    def rate(self) -> float:
        return self.examples / self.seconds if self.seconds else 0.0


def _nonfinite_inside(v: Any) -> bool:
    if isinstance(v, str):
        return v in NONFINITE
    if isinstance(v, float):
        return v != v or v in (float("inf"), float("-inf"))
    if isinstance(v, list):
        return any(_nonfinite_inside(x) for x in v)
    if isinstance(v, dict):
        return any(_nonfinite_inside(x) for x in v.values())
    return False


def disagreement(op: str, answers: dict[str, Answer], level: str,
                 args: Optional[dict[str, Any]] = None) -> Optional[str]:
    """Why these answers to one call are not acceptable together, or None."""
    for label, a in answers.items():
        if a.kind in ("crash", "timeout", "protocol-error"):
            return f"{label}: {a.kind} ({a.note})"
        if a.kind == "result" and _nonfinite_inside(a.value):
            return f"{label}: a non-finite value in the result"
    voting = {label: a for label, a in answers.items() if a.kind in ("result", "error")}
    if len(voting) < 2:
        return None
    (ref_label, ref), *others = voting.items()
    node = catalogue().ops[op].result
    for label, a in others:
        if a.summary() != ref.summary():
            return f"{ref_label} answers {ref.summary()}, {label} answers {a.summary()}"
        if a.kind == "result":
            diffs = compare(ref.value, a.value, node, level, args)
            if diffs:
                d = diffs[0]
                return (f"{ref_label} and {label} differ at {d.path or 'value'}: {d.want!r} vs {d.got!r}"
                        + (f" ({d.ulps} ulps)" if d.ulps is not None else ""))
    return None


def fuzz_op(op: str, clients: list[Client], examples: int, seed: int, level: str,
            nonfinite: bool) -> OpFuzz:
    out = OpFuzz(op, nonfinite)

    @settings(max_examples=examples, deadline=None, database=None, report_multiple_bugs=False,
              suppress_health_check=list(HealthCheck), phases=[Phase.generate, Phase.shrink])
    @given(args_for(op, nonfinite))
    def prop(args: dict[str, Any]) -> None:
        out.examples += 1
        answers = {c.impl.label: c.call(op, args) for c in clients}
        if sum(a.kind in ("result", "error") for a in answers.values()) >= 2:
            out.compared += 1
        if any(a.kind == "result" for a in answers.values()):
            out.results += 1
        problem = disagreement(op, answers, level, args)
        if problem:
            raise Disagreement(problem, args, answers)

    start = time.monotonic()
    try:
        hseed(seed)(prop)()
    except Disagreement as d:
        out.problem, out.args = d.problem, d.call_args
        out.answers = {k: (a.summary() if a.kind != "result" else json.dumps(a.value)) for k, a in d.answers.items()}
    except Unsatisfiable:
        pass
    out.seconds = time.monotonic() - start
    return out


def regression_case(f: OpFuzz, seed: int) -> tuple[dict[str, Any], bool]:
    """(the case, whether its expectation comes from an oracle)."""
    digest = hashlib.sha256(json.dumps(f.args, sort_keys=True).encode()).hexdigest()[:10]
    short = f.op.split(".", 1)[1].replace("_", "-")
    answers = "; ".join(f"{k}: {v}" for k, v in f.answers.items())
    case: dict[str, Any] = {
        "id": f"regression/{short}-{digest}",
        "description": f"Found by cgspec fuzz (seed {seed}): {f.problem}. Answers then: {answers}",
        "flags": ["fuzz"], "provenance": "regression", "seed": seed, "found_by": "cgspec fuzz",
        "args": f.args,
    }
    expected = oracle.spec_call(f.op, f.args)
    if expected is None:
        return case, False
    kind, value = expected
    if kind == "error":
        case["expect_error"] = value
    else:
        case["expect"] = value
    return case, True


def write_regression(f: OpFuzz, seed: int, cases_dir: Path = CASES, pending_dir: Path = ROOT / "results" / "fuzz") -> str:
    """Append the shrunk failure to cases/regressions/<op>.json (or results/fuzz/ without an oracle)."""
    case, has_oracle = regression_case(f, seed)
    if has_oracle:
        path = cases_dir / "regressions" / f"{f.op.replace('.', '_')}.json"
        op = catalogue().ops[f.op]
        doc = load_file(path) if path.exists() else {
            "op": f.op, "spec": op.spec,
            "notes": {"fuzz": "A shrunk input on which cgspec fuzz found implementations disagreeing, "
                              "crashing or returning a non-finite value; expected value from the oracle."},
            "cases": []}
        if all(c["id"] != case["id"] for c in doc["cases"]):
            doc["cases"].append(case)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    else:
        path = pending_dir / f"{case['id'].replace('/', '_')}.json"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps({"op": f.op, "no_oracle": True, "case": case}, indent=1) + "\n",
                        encoding="utf-8")
    try:
        return str(path.relative_to(ROOT))
    except ValueError:
        return str(path)
