"""A student's renderer with one realistic bug, for the gallery tests: the Python reference
with the bump gradient's components swapped before bump.apply (BUG=swap-bu-bv), or the
lecture's unnormalised Blinn normal N + D instead of bump.apply (BUG=lecture-normal)."""

import os
import sys

from cgref import bump
from cgref.driver import main

bug = os.environ.get("BUG", "swap-bu-bv")
if bug == "swap-bu-bv":
    original = bump.pattern

    def pattern(name, uu, vv):
        p = original(name, uu, vv)
        return bump.Bump(p.b, p.bv, p.bu)
    bump.pattern = pattern
elif bug == "lecture-normal":
    def apply(n, du, dv, bu, bv):
        # the slide's N' = N + D with N = Pu x Pv, A = N x Pv, B = N x Pu: no 1/|N|, no orientation
        return bump.blinn_normal(du, dv, bu, bv, "lecture").n_prime
    bump.apply = apply

sys.exit(main())
