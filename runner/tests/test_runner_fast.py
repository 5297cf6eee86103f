"""The fast paths of cgspec run give the answers of the plain ones."""

from __future__ import annotations

import json
import math

from cgspec import cases as C
from cgspec.cases import Case, case_files, load_cases, parse_with_raw_args
from cgspec.catalogue import catalogue
from cgspec.run import byte_match, judge
from cgspec.session import SLOW, parse_protocol


def test_the_cached_vector_set_is_the_files_as_the_json_module_reads_them(tmp_path, monkeypatch):
    monkeypatch.setattr(C, "CACHE_DIR", tmp_path)
    files = case_files()
    fresh = load_cases(files)                       # parses and writes the cache
    assert list(tmp_path.iterdir()), "no cache file written"
    cached = load_cases(files)                      # reads it
    plain = [(json.load(open(f))["op"], c) for f in files for c in json.load(open(f))["cases"]]
    assert len(fresh) == len(cached) == len(plain)
    for a, b, (op, c) in zip(fresh, cached, plain):
        assert a.op == b.op == op and a.id == b.id == c["id"]
        assert json.dumps(b.data, sort_keys=True) == json.dumps(c, sort_keys=True)
        assert json.loads(b.raw_args) == c["args"]


def test_raw_args_keep_the_tokens_and_drop_only_whitespace():
    doc, raws = parse_with_raw_args('{"op": "x", "cases": [{"id": "a", "args": {"p": [ -0 , 1e2, 5.0 ],'
                                    ' "s": "a b\\" c"}}, {"id": "b", "args": 3}]}')
    assert raws == ['{"p":[-0,1e2,5.0],"s":"a b\\" c"}', "3"]
    assert doc["cases"][0]["args"] == {"p": [0, 100.0, 5.0], "s": 'a b" c'}


def test_replies_orjson_would_read_differently_are_read_by_the_json_module():
    nan = parse_protocol('{"type":"result","id":1,"value":[NaN]}')
    assert math.isnan(nan["value"][0]) and SLOW in nan
    big = parse_protocol('{"type":"result","id":1,"value":18446744073709551616}')
    assert big["value"] == 2 ** 64 and type(big["value"]) is int
    small = parse_protocol('{"type":"result","id":1,"value":[0.0000000000000000001234,1]}')
    assert SLOW not in small and small["value"] == [1.234e-19, 1]


def test_the_byte_match_shortcut_never_passes_what_the_comparison_fails():
    cat = catalogue()
    op = "clip.lb_rule"
    expect = {"action": "no_change", "t": None}
    case = Case(op, "t/x", {"id": "t/x", "args": {}, "expect": expect}, "x.json", "",
                expect_bytes=C.canonical_json(expect))
    same = parse_protocol('{"type":"result","id":1,"value":{"t":null,"action":"no_change"}}')
    assert byte_match(case, same) and judge(case, same, "strict", cat)[0] == "pass"
    nan = parse_protocol('{"type":"result","id":1,"value":{"action":"no_change","t":NaN}}')
    assert not byte_match(case, nan) and judge(case, nan, "strict", cat)[0] == "fail"
    minus = parse_protocol('{"type":"result","id":1,"value":{"action":"no_change","t":-0.0}}')
    assert not byte_match(case, minus) and judge(case, minus, "strict", cat)[0] == "fail"
    assert C.canonical_json({"x": "NaN"}) is None    # a non-finite string fails every comparison
