"""Procedural and image textures: spec/texture.md, one function per section, in the spec's
operation order. The uv mappings (plane, triangle, sphere) are in cgref.uv."""

from __future__ import annotations

import math
from typing import NamedTuple

from .errors import invalid, out_of_range, degenerate
from .numerics import INT32_MAX, INT32_MIN, c_rem, floor_mod, trunc_int32

PERIOD = 50
HALF = 25
MODES = ("lecture", "periodic")

INT64_MIN = -(2**63)
INT64_MAX = 2**63 - 1


class Image(NamedTuple):
    """A decoded image (spec/numerics.md): pixels flat, row-major, row 0 at the top."""

    width: int
    height: int
    channels: int
    maxval: int
    pixels: tuple[int, ...]


# spec/texture.md#conventions

def floor_int32(x: float) -> int:
    """floor(x) as an int32: NaN is invalid, anything outside int32 out of range."""
    if math.isnan(x):
        raise invalid("NaN where an int is needed")
    if math.isinf(x):
        raise out_of_range(f"{x} converted to int")
    i = math.floor(x)
    if i < INT32_MIN or i > INT32_MAX:
        raise out_of_range(f"floor({x!r}) is outside int32")
    return i


def check_dim(n: int, name: str) -> None:
    """A width or height: an int in [1, 2^31 - 1] (never cast from a double)."""
    if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= INT32_MAX:
        raise invalid(f"{name} must be an integer in [1, 2147483647]")


def _not_nan(x: float, name: str) -> None:
    # Infinity is left to the conversion, which calls it out_of_range (numerics.md).
    if math.isnan(x):
        raise invalid(f"{name} is NaN")


def _mode(mode: str) -> None:
    if mode not in MODES:
        raise invalid("mode must be lecture or periodic")


def _cell_index(x: float, n: int, mode: str) -> int:
    """The lecture's `(int)x % n` (truncating cast, C remainder) or its seamless fix."""
    if mode == "lecture":
        return c_rem(trunc_int32(x), n)
    return floor_mod(floor_int32(x), n)


# spec/texture.md#stripes

def stripes(x: float, mode: str) -> str:
    _not_nan(x, "x")
    _mode(mode)
    r = _cell_index(x, PERIOD, mode)
    # In lecture mode r <= 0 for every x <= -1, so the whole negative side is red.
    return "red" if r < HALF else "blue"


# spec/texture.md#checks

def checks(x: float, y: float, mode: str) -> str:
    _not_nan(x, "x")
    _not_nan(y, "y")
    _mode(mode)
    rx = _cell_index(x, PERIOD, mode)
    ry = _cell_index(y, PERIOD, mode)
    if (rx < HALF and ry < HALF) or (rx >= HALF and ry >= HALF):
        return "cyan"
    return "magenta"


# spec/texture.md#tile

def tile(x: float, y: float, width: int, height: int, mode: str) -> tuple[int, int]:
    _not_nan(x, "x")
    _not_nan(y, "y")
    check_dim(width, "width")
    check_dim(height, "height")
    _mode(mode)
    # Lecture mode returns C's negative index for x <= -1 on purpose: texture.sample
    # is where the out-of-bounds access is rejected.
    return (_cell_index(x, width, mode), _cell_index(y, height, mode))


# spec/texture.md#stretch

def _cell(t: float, n: int) -> int:
    # Clamp on the double first, so the conversion never sees a value outside [0, n).
    if t < 0:
        return 0
    if t >= n:
        return n - 1
    return math.floor(t)


ORIENTATIONS = ("upright", "tile")


def stretch(x: float, y: float, region, width: int, height: int,
            orientation: str = "upright") -> tuple[int, int]:
    """Nearest texel of a width x height image stretched over `region` (y up): upright (row 0
    along ymax), or as `tile` orients it (row 0 along ymin, rows growing with y)."""
    if not (math.isfinite(x) and math.isfinite(y)):
        raise invalid("x and y must be finite")
    xmin, ymin, xmax, ymax = region
    if not all(math.isfinite(b) for b in (xmin, ymin, xmax, ymax)):
        raise invalid("region has a non-finite bound")
    if xmin > xmax or ymin > ymax:
        raise invalid("region is inverted")
    check_dim(width, "width")
    check_dim(height, "height")
    rw = xmax - xmin
    rh = ymax - ymin
    if not (math.isfinite(rw) and math.isfinite(rh)):
        raise out_of_range("region extent overflows binary64")
    if rw == 0 or rh == 0:
        raise degenerate("zero-width or zero-height region")
    ox = x - xmin
    oy = ymax - y if orientation == "upright" else y - ymin     # row 0: the top edge, or the bottom
    sx = ox / rw                       # divide first, then scale: pinned order
    sy = oy / rh
    tx = sx * width
    ty = sy * height
    if not all(math.isfinite(t) for t in (ox, oy, sx, sy, tx, ty)):
        raise out_of_range("a stretch intermediate overflows binary64")
    return (_cell(tx, width), _cell(ty, height))


# spec/texture.md#sample

def check_image(img: Image) -> None:
    """The structural rules of spec/texture.md#sample; any failure is invalid_argument."""
    for name in ("width", "height", "channels", "maxval"):
        val = getattr(img, name)
        if isinstance(val, bool) or not isinstance(val, int):
            raise invalid(f"image.{name} must be an integer")
    if not (0 <= img.width <= INT32_MAX and 0 <= img.height <= INT32_MAX):
        raise invalid("image width and height must be in [0, 2147483647]")
    if img.channels not in (1, 3):
        raise invalid("image.channels must be 1 or 3")
    if not 1 <= img.maxval <= 65535:
        raise invalid("image.maxval must be in [1, 65535]")
    if len(img.pixels) != img.width * img.height * img.channels:
        raise invalid("image.pixels has the wrong length")
    for s in img.pixels:
        if isinstance(s, bool) or not isinstance(s, int) or not 0 <= s <= img.maxval:
            raise invalid("image sample is not an integer in [0, maxval]")


def clip_unit(r: float) -> float:
    """The lecture's clip(): <= 0 becomes +0.0 (never -0.0), > 1 becomes 1.0."""
    if r <= 0.0:
        return 0.0
    if r > 1.0:
        return 1.0
    return r


def sample(img: Image, h: int, v: int, full_factor: float) -> tuple[float, float, float]:
    """myImage[h][v]: h the column, v the row (row 0 at the top), scaled and clipped."""
    check_image(img)
    for name, i in (("h", h), ("v", v)):
        if isinstance(i, bool) or not isinstance(i, int) or not INT64_MIN <= i <= INT64_MAX:
            raise invalid(f"{name} must be an integer within int64")
    if not math.isfinite(full_factor):
        raise invalid("full_factor must be finite")
    return texel(img, h, v, full_factor)


def texel(img: Image, h: int, v: int, full_factor: float) -> tuple[float, float, float]:
    """The lookup of sample() after its validation, for a caller that validated img once
    (spec/render.md#textures): out_of_range outside the image, as sample()."""
    if not (0 <= h < img.width and 0 <= v < img.height):
        raise out_of_range(f"texel ({h}, {v}) is outside the {img.width} x {img.height} image")
    base = (v * img.width + h) * img.channels
    if img.channels == 3:
        sr, sg, sb = img.pixels[base], img.pixels[base + 1], img.pixels[base + 2]
    else:
        sr = sg = sb = img.pixels[base]
    m = float(img.maxval)              # maxval, not 255: identical for 8-bit images
    return (clip_unit(full_factor * (sr / m)),
            clip_unit(full_factor * (sg / m)),
            clip_unit(full_factor * (sb / m)))
