"""Shapely's clip_by_rect (GEOS rectangle clipping) as a cgspec implementation of
clip.cohen_sutherland and clip.liang_barsky: the segment as a LineString, the window as the
rectangle; an empty result is a rejection, a line is the clipped segment (its first and last
coordinates, in the direction GEOS returns them)."""

import os
import sys

sys.path.insert(0, os.path.dirname(__file__))

import shapely  # noqa: E402
from shapely.geometry import LineString  # noqa: E402

from clip_common import CLIP_OPS, result, segment  # noqa: E402
from protocol import PeerError, serve  # noqa: E402


def clip(args):
    (x0, y0), (x1, y1), (xmin, ymin, xmax, ymax) = segment(args)
    out = shapely.clip_by_rect(LineString([(x0, y0), (x1, y1)]), xmin, ymin, xmax, ymax)
    if out.is_empty:
        return result()
    if out.geom_type != "LineString":
        raise PeerError("invalid_argument", f"clip_by_rect gave a {out.geom_type}: {out.wkt[:200]}")
    coords = list(out.coords)
    return result(coords[0], coords[-1])


if __name__ == "__main__":
    sys.exit(serve("Shapely clip_by_rect", f"shapely {shapely.__version__} GEOS {shapely.geos_version_string}",
                   {op: clip for op in CLIP_OPS}))
