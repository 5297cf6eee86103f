"""The Python reference with a disagreement planted in one op (PLANT_OP): where the reference
answers a result, this answers the error `degenerate`. For testing that `cgspec fuzz` finds a
disagreement in any area and writes a regression vector with the oracle's expected value."""

import os
import sys

from cgref import driver, protocol
from cgref.errors import CgError

real_call = protocol.call
PLANT_OP = os.environ["PLANT_OP"]


def call(op, args):
    value = real_call(op, args)
    if op == PLANT_OP:
        raise CgError("degenerate", "planted disagreement")
    return value


protocol.call = call      # the protocol loop looks its call up at each message
sys.exit(driver.main())
