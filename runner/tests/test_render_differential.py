"""Differential check of render.scene across the three references: the vectors' scenes with
one to three values replaced (a wrong type, a non-finite number, an out-of-range size, an
unknown name, a key removed), each answered with the same image or the same error code by
python, cpp and rust. Skipped where a driver is not built."""

from __future__ import annotations

import copy
import json
import random

import pytest

from cgspec.client import Client
from cgspec.impls import BUILT, reference
from cgspec.vectors.hand_render import SCENE
from cgspec.vectors.render import scene_specs

pytestmark = pytest.mark.skipif(not all(p.exists() for p in BUILT.values()), reason="cpp or rust driver not built")

VALUES = [None, 0, -1, 1, 2.5, "x", "NaN", "Infinity", [], {}, [1, 2], [1, 2, 3], [0, 0, 0], True, 4097, 1e308,
          -0.0, {"xmin": 0, "ymin": 0, "xmax": 0, "ymax": 1}, {"pattern": "bogus"}, {"kind": "tile"}, {"radius": 0}]


def _paths(v, p=()):
    yield p
    if isinstance(v, dict):
        for k, x in v.items():
            if k != "pixels":
                yield from _paths(x, p + (k,))
    elif isinstance(v, list) and len(v) < 10:
        for i, x in enumerate(v):
            yield from _paths(x, p + (i,))


def _mutate(r: random.Random, s: dict) -> dict:
    s = copy.deepcopy(s)
    for _ in range(r.randint(1, 3)):
        p = r.choice([p for p in _paths(s) if p])
        target = s
        for k in p[:-1]:
            target = target[k]
        if isinstance(target, dict) and r.random() < 0.2:
            del target[p[-1]]
        else:
            target[p[-1]] = copy.deepcopy(r.choice(VALUES))
    for k in ("width", "height"):                 # keep the images small; 4097 stays (too large)
        if isinstance(s.get(k), int) and not isinstance(s[k], bool) and 16 < s[k] != 4097:
            s[k] = 8
    return s


def test_references_agree_on_mutated_scenes():
    r = random.Random(12)
    base = [c["args"]["scene"] for c in SCENE if isinstance(c["args"]["scene"], dict)]
    base += [s for _, _, _, s in scene_specs()]
    clients = [Client(reference(n)) for n in ("python", "cpp", "rust")]
    try:
        for _ in range(250):
            s = _mutate(r, r.choice(base))
            answers = [c.call("render.scene", {"scene": s}) for c in clients]
            keys = {(a.kind, a.code, json.dumps(a.value, sort_keys=True)) for a in answers}
            assert len(keys) == 1, (json.dumps(s)[:400], [(a.kind, a.code, a.note) for a in answers])
            assert answers[0].kind in ("result", "error")
    finally:
        for c in clients:
            c.close()
