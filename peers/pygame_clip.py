"""pygame's Rect.clipline as a cgspec implementation of clip.cohen_sutherland and clip.liang_barsky.

The window becomes Rect(xmin, ymin, xmax - xmin + 1, ymax - ymin + 1): the same integer
points as the closed window (a Rect's right and bottom edges are exclusive)."""

import os
import sys

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
sys.path.insert(0, os.path.dirname(__file__))

import pygame  # noqa: E402

from clip_common import CLIP_OPS, integers, result, segment  # noqa: E402
from protocol import serve  # noqa: E402


def clip(args):
    (x0, y0), (x1, y1), (xmin, ymin, xmax, ymax) = segment(args)
    x0, y0, x1, y1, xmin, ymin, xmax, ymax = integers(x0, y0, x1, y1, xmin, ymin, xmax, ymax)
    rect = pygame.Rect(xmin, ymin, xmax - xmin + 1, ymax - ymin + 1)
    got = rect.clipline(x0, y0, x1, y1)
    return result(*got) if got else result()


if __name__ == "__main__":
    sys.exit(serve("pygame Rect.clipline", pygame.version.ver, {op: clip for op in CLIP_OPS}))
