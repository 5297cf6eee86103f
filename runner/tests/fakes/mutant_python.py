"""The Python reference with one realistic bug planted, for testing that fuzzing finds bugs.

MUTANT=lb-ge: Liang-Barsky's entering test `t > t0` written `t >= t0` (so t = 0 replaces V0
and the -0.0 of an unclipped endpoint is lost). MUTANT=cs-order: Cohen-Sutherland clips
bottom before left. MUTANT=cs-open: the outcode treats the border as outside (an open window).
MUTANT=cs-fma: an honest port, not a bug: cs_intersect's `r + t * d` as one fused multiply-add
(correctly rounded once, as a C++ build with -ffp-contract=fast does); it must pass the tolerant
level. MUTANT=tri-open: uv.triangle's inside test with `> 0` (a vertex or an edge is outside).
MUTANT=cross-sign: bump.exact_normal's N' as Pv' x Pu' (the opposite sign).
For the runner's hints (runner/cgspec/vectors/hints.json): MUTANT=outcode-slide codes the
outcode from the slide's diagram (above, left, below, right = 8, 4, 2, 1); MUTANT=pq-zero-sign
writes lb_pq's p as x0 - x1 (so +0.0 where -dx is -0.0); MUTANT=checks-235 uses the OCR's
`>= 235`; MUTANT=stretch-flip lays stretch's rows up from ymin (the tile orientation);
MUTANT=wv-fma fuses window_to_viewport's `(p - min) * s + v.min` (an honest port: only the
last bits differ).
"""

import os
import sys
from fractions import Fraction

from cgref import bump, clip, texture, uv
from cgref.driver import main

mutant = os.environ.get("MUTANT", "")
if mutant == "lb-ge":
    original = clip.lb_rule_step

    def lb_rule_step(p, q, t0, t1):
        r = original(p, q, t0, t1)
        if p < 0 and r.action == "no_change" and r.t is not None and r.t == t0:
            return clip.LbRuleResult("replace_v0", r.t)
        return r
    clip.lb_rule_step = lb_rule_step
elif mutant == "cs-order":
    clip.CS_BOUNDARIES = (("top", clip.TOP), ("bottom", clip.BOTTOM), ("left", clip.LEFT), ("right", clip.RIGHT))
elif mutant == "cs-open":
    def outcode(p, w):
        clip.validate_point(p)
        clip.validate_window(w)
        x, y = p
        code = clip.TOP if y >= w.ymax else (clip.BOTTOM if y <= w.ymin else 0)
        return code | (clip.RIGHT if x >= w.xmax else (clip.LEFT if x <= w.xmin else 0))
    clip.outcode = outcode
elif mutant == "cs-fma":
    def fma(a, b, c):
        return float(Fraction(a) * Fraction(b) + Fraction(c))

    def cs_intersect(r, o, boundary, w):
        (rx, ry), (ox, oy) = r, o
        if boundary in ("top", "bottom"):
            yb = w.ymax if boundary == "top" else w.ymin
            t = (yb - ry) / (oy - ry)
            return (clip.clamp_between(fma(t, ox - rx, rx), rx, ox), yb)
        xb = w.xmin if boundary == "left" else w.xmax
        t = (xb - rx) / (ox - rx)
        return (xb, clip.clamp_between(fma(t, oy - ry, ry), ry, oy))
    clip.cs_intersect = cs_intersect
elif mutant == "outcode-slide":
    def outcode(p, w):
        clip.validate_point(p)
        clip.validate_window(w)
        x, y = p
        code = 8 if y > w.ymax else (2 if y < w.ymin else 0)
        return code | (1 if x > w.xmax else (4 if x < w.xmin else 0))
    clip.outcode = outcode
elif mutant == "pq-zero-sign":
    original_pq = clip.lb_pq

    def lb_pq(p0, p1, w):
        (x0, y0), (x1, y1) = p0, p1
        return [(x0 - x1, q) if i == 0 else ((y0 - y1, q) if i == 2 else (p, q))
                for i, (p, q) in enumerate(original_pq(p0, p1, w))]
    clip.lb_pq = lb_pq
elif mutant == "checks-235":
    def checks(x, y, mode):
        r = original_checks(x, y, mode)
        rx = texture._cell_index(x, texture.PERIOD, mode)
        ry = texture._cell_index(y, texture.PERIOD, mode)
        return "cyan" if (rx < 25 and ry < 25) or (rx >= 25 and ry >= 235) else "magenta"
    original_checks = texture.checks
    texture.checks = checks
elif mutant == "stretch-flip":
    original_stretch = texture.stretch

    def stretch(x, y, region, width, height, orientation="upright"):
        return original_stretch(x, y, region, width, height, "tile" if orientation == "upright" else "upright")
    texture.stretch = stretch
elif mutant == "wv-fma":
    original_wv = clip.window_to_viewport

    def window_to_viewport(p, w, v):
        original_wv(p, w, v)                          # its checks and errors, unchanged
        sx, sy = (v.xmax - v.xmin) / (w.xmax - w.xmin), (v.ymax - v.ymin) / (w.ymax - w.ymin)
        return (float(Fraction(p[0] - w.xmin) * Fraction(sx) + Fraction(v.xmin)),
                float(Fraction(p[1] - w.ymin) * Fraction(sy) + Fraction(v.ymin)))
    clip.window_to_viewport = window_to_viewport
elif mutant == "tri-open":
    original_triangle = uv.triangle

    def triangle(*args):
        r = original_triangle(*args)
        return dict(r, inside=all(w > 0 for w in r["bary"]))
    uv.triangle = triangle
elif mutant == "cross-sign":
    original_exact = bump.exact_normal

    def exact_normal(*args):
        r = original_exact(*args)
        return bump.ExactNormal(r.n, r.pu_prime, r.pv_prime, tuple(-x for x in r.n_prime))
    bump.exact_normal = exact_normal

sys.exit(main())
