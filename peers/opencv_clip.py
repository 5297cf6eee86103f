"""OpenCV's clipLine as a cgspec implementation of clip.cohen_sutherland and clip.liang_barsky.

cv2.clipLine(rect, pt1, pt2) with rect = (xmin, ymin, xmax - xmin + 1, ymax - ymin + 1): the
same integer points as the closed window (OpenCV's rectangles are half-open)."""

import os
import sys

sys.path.insert(0, os.path.dirname(__file__))

import cv2  # noqa: E402

from clip_common import CLIP_OPS, integers, result, segment  # noqa: E402
from protocol import serve  # noqa: E402


def clip(args):
    (x0, y0), (x1, y1), (xmin, ymin, xmax, ymax) = segment(args)
    x0, y0, x1, y1, xmin, ymin, xmax, ymax = integers(x0, y0, x1, y1, xmin, ymin, xmax, ymax)
    ok, p0, p1 = cv2.clipLine((xmin, ymin, xmax - xmin + 1, ymax - ymin + 1), (x0, y0), (x1, y1))
    return result(p0, p1) if ok else result()


if __name__ == "__main__":
    sys.exit(serve("OpenCV clipLine", cv2.__version__, {op: clip for op in CLIP_OPS}))
