"""The Python reference with one realistic bug planted, for testing that fuzzing finds bugs.

MUTANT=lb-ge: Liang-Barsky's entering test `t > t0` written `t >= t0` (so t = 0 replaces V0
and the -0.0 of an unclipped endpoint is lost). MUTANT=cs-order: Cohen-Sutherland clips
bottom before left.
"""

import os
import sys

from cgref import clip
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

sys.exit(main())
