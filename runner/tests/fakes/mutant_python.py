"""The Python reference with one realistic bug planted, for testing that fuzzing finds bugs.

MUTANT=lb-ge: Liang-Barsky's entering test `t > t0` written `t >= t0` (so t = 0 replaces V0
and the -0.0 of an unclipped endpoint is lost). MUTANT=cs-order: Cohen-Sutherland clips
bottom before left. MUTANT=cs-open: the outcode treats the border as outside (an open window).
MUTANT=cs-fma: an honest port, not a bug: cs_intersect's `r + t * d` as one fused multiply-add
(correctly rounded once, as a C++ build with -ffp-contract=fast does); it must pass the tolerant
level. MUTANT=tri-open: uv.triangle's inside test with `> 0` (a vertex or an edge is outside).
MUTANT=cross-sign: bump.exact_normal's N' as Pv' x Pu' (the opposite sign).
"""

import os
import sys
from fractions import Fraction

from cgref import bump, clip, uv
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
