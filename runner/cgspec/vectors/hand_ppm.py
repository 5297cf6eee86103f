"""Hand-worked vectors for spec/ppm.md (`ppm.decode`): literal bytes, expected values typed in.

Every file below is written out byte by byte, and every expected image or error was worked
out by hand from the pseudo-code of spec/ppm.md (the working is in each description).
Nothing is computed here but the base64 encoding of the literal input bytes, which is the
argument's transport, not an expectation. runner/tests/test_vectors_ppm.py checks every
case against the independent oracle (cgspec.oracle.ppm).

Byte names used in the workings: LF = 0x0A, CR = 0x0D, TAB = 0x09, VT = 0x0B, FF = 0x0C;
'A' = 65, 'B' = 66, 'C' = 67, '#' = 35, 'c' = 99.
"""

from __future__ import annotations

import base64
from typing import Any

from . import common


def b64(data: bytes) -> str:
    return base64.b64encode(data).decode("ascii")


def img(width: int, height: int, channels: int, maxval: int, pixels: list[int]) -> dict[str, Any]:
    return {"width": width, "height": height, "channels": channels, "maxval": maxval, "pixels": pixels}


def hand(name: str, description: str, flags: list[str], data: bytes | None = None, *,
         expect: dict[str, Any] | None = None, detail: str | None = None,
         invalid: bool = False, args: dict[str, Any] | None = None) -> dict[str, Any]:
    """A ppm.decode hand case: literal bytes in, an image, `malformed` with its detail, or
    (a bad data argument) `invalid_argument` out."""
    if args is None:
        args = {"data": b64(data if data is not None else b"")}
    if invalid:
        return common.hand(f"ppm/{name}", description, flags, args, error="invalid_argument")
    if detail is not None:
        return common.hand(f"ppm/{name}", description, flags, args, error="malformed", detail=detail)
    assert expect is not None
    return common.hand(f"ppm/{name}", description, flags, args, expect=expect)


ABC = [65, 66, 67]

CASES: list[dict[str, Any]] = [
    # ---- well-formed files --------------------------------------------------------------
    hand("p6-1x1", "P6 LF 1 SP 1 LF 255 LF, then the three raster bytes 0x0A 0x80 0xFF: maxval 255 < 256, "
         "so one byte a sample; the samples are the bytes 10, 128, 255 (a raster byte 0x0A is a sample, "
         "not whitespace).", ["basic"],
         b"P6\n1 1\n255\n\x0a\x80\xff", expect=img(1, 1, 3, 255, [10, 128, 255])),
    hand("p6-2x2-row-order", "P6 2 2 255 with spaces as separators; raster red, green (row 0, the top "
         "row), blue, white (row 1). pixels are flat, row-major, row 0 first: the bytes in file order.",
         ["basic"],
         b"P6 2 2 255\n\xff\x00\x00\x00\xff\x00\x00\x00\xff\xff\xff\xff",
         expect=img(2, 2, 3, 255, [255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255])),
    hand("p3-feep", "The example of ppm(5): 4 x 4, maxval 15, a comment line, samples separated by runs "
         "of spaces. Row 0 has (15,0,15) in its last pixel, row 1 (0,15,7) in its second, row 2 (0,15,7) "
         "in its third, row 3 (15,0,15) in its first; every other sample is 0.", ["basic", "plain"],
         b"P3\n# feep.ppm\n4 4\n15\n"
         b" 0  0  0    0  0  0    0  0  0   15  0 15\n"
         b" 0  0  0    0 15  7    0  0  0    0  0  0\n"
         b" 0  0  0    0  0  0    0 15  7    0  0  0\n"
         b"15  0 15    0  0  0    0  0  0    0  0  0\n",
         expect=img(4, 4, 3, 15, [0, 0, 0, 0, 0, 0, 0, 0, 0, 15, 0, 15,
                                  0, 0, 0, 0, 15, 7, 0, 0, 0, 0, 0, 0,
                                  0, 0, 0, 0, 0, 0, 0, 15, 7, 0, 0, 0,
                                  15, 0, 15, 0, 0, 0, 0, 0, 0, 0, 0, 0])),
    hand("p6-16bit", "P6 2 x 1, maxval 65535 > 255: two bytes a sample, most significant first. Bytes "
         "00 00 | 01 00 | FF FF | 12 34 | 00 01 | 80 00 are 0, 256, 65535, 0x1234 = 4660, 1, 0x8000 = 32768. "
         "Not rescaled.", ["sixteen-bit"],
         b"P6\n2 1\n65535\n\x00\x00\x01\x00\xff\xff\x12\x34\x00\x01\x80\x00",
         expect=img(2, 1, 3, 65535, [0, 256, 65535, 4660, 1, 32768])),
    hand("p6-maxval-256", "maxval 256 is the smallest with two-byte samples (ppm(5): 1 byte if maxval < 256): "
         "01 00 | 00 FF | 00 01 are 256, 255, 1.", ["sixteen-bit"],
         b"P6\n1 1\n256\n\x01\x00\x00\xff\x00\x01", expect=img(1, 1, 3, 256, [256, 255, 1])),
    hand("p6-maxval-1", "maxval 1 (the smallest allowed): one byte a sample, each 0 or 1: 01 00 01.", ["basic"],
         b"P6\n1 1\n1\n\x01\x00\x01", expect=img(1, 1, 3, 1, [1, 0, 1])),
    hand("p5-gray", "P5 (raw PGM) 3 x 1, maxval 255: one sample a pixel, channels 1: 00 7F FF are 0, 127, 255.",
         ["gray"], b"P5\n3 1\n255\n\x00\x7f\xff", expect=img(3, 1, 1, 255, [0, 127, 255])),
    hand("p5-16bit", "P5 1 x 2, maxval 1000 > 255: 03 E8 | 00 07 are 1000 (row 0) and 7 (row 1).",
         ["gray", "sixteen-bit"], b"P5\n1 2\n1000\n\x03\xe8\x00\x07", expect=img(1, 2, 1, 1000, [1000, 7])),
    hand("p2-gray", "P2 (plain PGM) 2 x 2, maxval 9: samples 0 9 / 3 4, channels 1.", ["gray", "plain"],
         b"P2\n2 2\n9\n0 9\n3 4\n", expect=img(2, 2, 1, 9, [0, 9, 3, 4])),
    hand("p3-maxval-65535", "P3 with maxval 65535: samples 65535 0 32768 are decimal tokens, any size up to "
         "maxval.", ["plain", "sixteen-bit"],
         b"P3\n1 1\n65535\n65535 0 32768\n", expect=img(1, 1, 3, 65535, [65535, 0, 32768])),
    hand("p5-sample-at-maxval", "P5 2 x 1, maxval 200: C8 00 are 200 (= maxval, allowed) and 0.", ["gray", "sample-exceeds"],
         b"P5\n2 1\n200\n\xc8\x00", expect=img(2, 1, 1, 200, [200, 0])),

    # ---- whitespace ---------------------------------------------------------------------
    hand("vt-ff-whitespace", "P3 VT 1 FF 1 VT 255 FF 1 SP 2 SP 3 VT: VT (0x0B) and FF (0x0C) are whitespace "
         "(ppm(5)'s definition, C isspace); every separator, the byte after maxval and the byte after the "
         "last sample are VT or FF. netpbm 11.01 stops with 'junk in file' at the first VT; Pillow agrees "
         "with the spec.", ["vt-ff", "plain"],
         b"P3\x0b1\x0c1\x0b255\x0c1 2 3\x0b", expect=img(1, 1, 3, 255, [1, 2, 3])),
    hand("ff-between-tokens-p6", "P6 SP FF 1 SP FF 1 FF 255 FF ABC: runs of whitespace mixing FF; the FF after "
         "maxval is the single delimiter.", ["vt-ff"],
         b"P6 \x0c1 \x0c1\x0c255\x0cABC", expect=img(1, 1, 3, 255, ABC)),
    hand("tab-cr-whitespace", "P6 TAB 1 CR 1 TAB 255 CR ABC: TAB and CR are whitespace; the CR after maxval "
         "delimits the raster.", ["basic"],
         b"P6\t1\r1\t255\rABC", expect=img(1, 1, 3, 255, ABC)),
    hand("nul-not-whitespace", "P6 NUL 1 1 255: the byte after the magic is 0x00, not one of the six "
         "whitespace bytes: bad_header.", ["bad-header"],
         b"P6\x001 1\n255\nABC", detail="bad_header"),
    hand("nbsp-not-whitespace", "P6 SP 1 0xA0 1 ...: the width's digits '1' are ended by 0xA0 (Latin-1 "
         "no-break space), not whitespace: bad_header.", ["bad-header"],
         b"P6 1\xa01 255\nABC", detail="bad_header"),

    # ---- comments -----------------------------------------------------------------------
    hand("comment-lines", "Comment lines after the magic and after the size: '# made by hand' LF and "
         "'# another' LF are removed; the header is P6 LF 1 SP 1 LF 255 LF.", ["comment"],
         b"P6\n# made by hand\n1 1\n# another\n255\nABC", expect=img(1, 1, 3, 255, ABC)),
    hand("comment-after-maxval-p6", "255#c LF ABC: the comment '#c LF' is removed (its LF with it), so the "
         "byte after the digits 255 is 'A': not a digit, not whitespace: bad_header. netpbm takes the "
         "comment's LF as the delimiter and decodes (65, 66, 67); Pillow fails like the spec.",
         ["comment-after-maxval", "bad-header"],
         b"P6\n1 1\n255#c\nABC", detail="bad_header"),
    hand("comment-after-maxval-then-newline", "255#c LF LF ABC: the comment is removed, the second LF is the "
         "single whitespace after maxval, the raster is ABC. netpbm reads the raster from the second LF: "
         "(10, 65, 66).", ["comment-after-maxval"],
         b"P6\n1 1\n255#c\n\nABC", expect=img(1, 1, 3, 255, ABC)),
    hand("comment-after-maxval-digit-raster", "255#c LF 123: once the comment is removed the raster's digits "
         "continue the maxval token, 255123, and the data ends before any whitespace after it: truncated. "
         "(ppm(5): 'the newline at the end of the comment is not sufficient to delimit the raster'.)",
         ["comment-after-maxval", "truncated"],
         b"P6\n1 1\n255#c\n123", detail="truncated"),
    hand("comment-crlf-after-maxval", "255#c CR LF ABC: the comment ends at the CR (which it includes); the LF "
         "after it is the single whitespace; the raster is ABC.", ["comment-after-maxval", "crlf"],
         b"P6\n1 1\n255#c\r\nABC", expect=img(1, 1, 3, 255, ABC)),
    hand("comment-in-token", "P3 1 1 then '25#c LF 5' LF: the comment is removed and the two digit runs join: "
         "maxval 255, samples 1 2 3. netpbm reads maxval 25 and then 5 as the first sample; Pillow agrees "
         "with the spec.", ["comment-in-token", "plain"],
         b"P3\n1 1\n25#c\n5\n1 2 3\n", expect=img(1, 1, 3, 255, [1, 2, 3])),
    hand("comment-splits-width", "P5 LF '1#x LF 2' SP 1 LF 255 LF: the width is 12 (the comment joins 1 and 2); "
         "12 x 1 gray, one byte a sample: the 12 bytes 'abcdefghijkl' are 97 ... 108.", ["comment-in-token", "gray"],
         b"P5\n1#x\n2 1\n255\nabcdefghijkl",
         expect=img(12, 1, 1, 255, [97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108])),
    hand("comment-after-magic", "P6#c LF 1 1 255: removing the comment leaves '1' right after the magic, and "
         "the magic must be followed by whitespace: bad_header. netpbm accepts; Pillow cannot identify it "
         "(its magic token is 'P6#c').", ["comment-after-magic", "bad-header"],
         b"P6#c\n1 1\n255\nABC", detail="bad_header"),
    hand("comment-after-magic-space", "P6 SP #c LF 1 1 255: the space after the magic is whitespace, then the "
         "comment is removed, then 1 1 255 LF ABC.", ["comment-after-magic", "comment"],
         b"P6 #c\n1 1\n255\nABC", expect=img(1, 1, 3, 255, ABC)),
    hand("comment-after-magic-then-space", "P6#c LF SP 1 1 255: the comment is removed and the space after it "
         "is the whitespace the magic needs.", ["comment-after-magic", "comment"],
         b"P6#c\n 1 1\n255\nABC", expect=img(1, 1, 3, 255, ABC)),
    hand("comment-cr-terminated", "P6 LF #c CR 1 1 LF 255 LF: a comment ends at a CR as well as at a LF.",
         ["comment"], b"P6\n#c\r1 1\n255\nABC", expect=img(1, 1, 3, 255, ABC)),
    hand("comment-unterminated", "P6 LF 1 1 LF '# no end': the comment runs to the end of the data, so the "
         "maxval is missing: truncated.", ["comment", "truncated"],
         b"P6\n1 1\n# no end", detail="truncated"),
    hand("comment-after-delimiter", "255 SP #c LF ABC: the space is the single whitespace after maxval, so the "
         "raster starts at '#': samples 35 ('#'), 99 ('c'), 10 (LF); ABC after it is not examined. netpbm "
         "and Pillow agree.", ["comment-after-delimiter", "trailing-data"],
         b"P6\n1 1\n255 #c\nABC", expect=img(1, 1, 3, 255, [35, 99, 10])),
    hand("comment-in-raster-p3", "P3 2 x 1 with '# first pixel' LF between the samples 3 and 4: the comment "
         "is removed; samples 1 ... 6.", ["comment-in-raster", "plain"],
         b"P3\n2 1\n255\n1 2 3 # first pixel\n4 5 6\n", expect=img(2, 1, 3, 255, [1, 2, 3, 4, 5, 6])),
    hand("comment-in-raster-joins", "P3 1 x 1, raster '1#x LF 2 3 4' LF: removing the comment joins 1 and 2 "
         "into the sample 12; then 3, 4. netpbm reads 1, 2, 3 (the comment acts as whitespace); Pillow agrees "
         "with the spec.", ["comment-in-raster", "comment-in-token", "plain"],
         b"P3\n1 1\n255\n1#x\n2 3 4\n", expect=img(1, 1, 3, 255, [12, 3, 4])),
    hand("comment-at-end-p3", "P3 1 1 255 then '1 2 3#end' with no LF: after the last sample's digits comes a "
         "comment running to the end of the data, so the sample's terminating whitespace is missing: truncated.",
         ["no-final-newline", "comment", "truncated"],
         b"P3\n1 1\n255\n1 2 3#end", detail="truncated"),
    hand("comment-at-end-after-whitespace", "P3 ... '1 2 3' LF '# end' with no LF: the LF ends the last sample; "
         "the unterminated comment after it is not examined.", ["trailing-data", "comment", "plain"],
         b"P3\n1 1\n255\n1 2 3\n# end", expect=img(1, 1, 3, 255, [1, 2, 3])),

    # ---- numbers ------------------------------------------------------------------------
    hand("sign-plus-width", "P3 LF +1 1: '+' is not a digit: bad_header (netpbm agrees; Pillow's int() "
         "accepts +1).", ["sign", "bad-header"],
         b"P3\n+1 1\n255\n1 2 3\n", detail="bad_header"),
    hand("sign-plus-sample", "P3 1 1 255 then '+1 2 3': the first sample starts with '+': bad_header.",
         ["sign", "bad-header", "plain"], b"P3\n1 1\n255\n+1 2 3\n", detail="bad_header"),
    hand("sign-minus-height", "P6 1 -1: '-' is not a digit: bad_header.", ["sign", "bad-header"],
         b"P6\n1 -1\n255\nABC", detail="bad_header"),
    hand("underscore-maxval", "maxval '2_55': the digits 2 are ended by '_', not whitespace: bad_header "
         "(Pillow's int() reads 255).", ["sign", "bad-header"],
         b"P3\n1 1\n2_55\n1 2 3\n", detail="bad_header"),
    hand("leading-zeros-maxval", "maxval 0255 is 255.", ["leading-zeros", "plain"],
         b"P3\n1 1\n0255\n1 2 3\n", expect=img(1, 1, 3, 255, [1, 2, 3])),
    hand("leading-zeros-long", "width 0000000000001 (13 digits), height 00000000000000000001 (20 digits), "
         "maxval 000000000000255 (15 digits): 1, 1, 255. Pillow refuses tokens over 10 characters.",
         ["leading-zeros"],
         b"P6\n0000000000001 00000000000000000001\n000000000000255\nABC", expect=img(1, 1, 3, 255, ABC)),
    hand("leading-zeros-sample", "P3 samples 0001, 00000000000002, 0: 1, 2, 0.", ["leading-zeros", "plain"],
         b"P3\n1 1\n255\n0001 00000000000002 0\n", expect=img(1, 1, 3, 255, [1, 2, 0])),
    hand("junk-terminator-width", "width '2x': the digits are ended by 'x': bad_header (netpbm reads 2 and goes "
         "on).", ["junk-terminator", "bad-header"],
         b"P3\n2x 1\n255\n1 2 3 4 5 6\n", detail="bad_header"),
    hand("junk-terminator-maxval", "'255XABC': maxval must be ended by a single whitespace byte; 'X' is not: "
         "bad_header (netpbm takes X as the delimiter).", ["junk-terminator", "bad-header"],
         b"P6\n1 1\n255XABC", detail="bad_header"),
    hand("magic-glued-to-width", "'P61 1 LF 255': no whitespace after the magic: bad_header (netpbm reads width "
         "1; Pillow: not a PPM file).", ["junk-terminator", "bad-header"],
         b"P61 1\n255\nABC", detail="bad_header"),
    hand("decimal-point", "width '1.0': '.' ends the digits: bad_header.", ["junk-terminator", "bad-header"],
         b"P6\n1.0 1\n255\nABC", detail="bad_header"),
    hand("sample-junk-terminator", "P3 last sample '3x': ended by 'x': bad_header.",
         ["junk-terminator", "bad-header", "plain"], b"P3\n1 1\n255\n1 2 3x\n", detail="bad_header"),
    hand("letters-for-width", "P6 LF 'one one 255': the width token starts with 'o': bad_header.",
         ["bad-header"], b"P6\none one 255\n", detail="bad_header"),

    # ---- zero size ----------------------------------------------------------------------
    hand("zero-width", "P6 0 1: width 0: bad_header (netpbm: 'Width is zero'; Pillow refuses).",
         ["zero-size", "bad-header"], b"P6\n0 1\n255\n", detail="bad_header"),
    hand("zero-height", "P3 1 0: height 0: bad_header.", ["zero-size", "bad-header"],
         b"P3\n1 0\n255\n", detail="bad_header"),
    hand("zero-width-before-maxval-zero", "'P6 0 0 0' at the end of the data: the width 0 is complete (a space "
         "follows it) and fails first: bad_header, not maxval_out_of_range or truncated.",
         ["zero-size", "bad-header", "precedence"], b"P6 0 0 0", detail="bad_header"),

    # ---- maxval -------------------------------------------------------------------------
    hand("maxval-zero", "maxval 0: maxval_out_of_range (it must be more than zero).", ["maxval-range"],
         b"P6\n1 1\n0\n\x00\x00\x00", detail="maxval_out_of_range"),
    hand("maxval-65536", "maxval 65536: maxval_out_of_range (it must be less than 65536).", ["maxval-range"],
         b"P3\n1 1\n65536\n1 2 3\n", detail="maxval_out_of_range"),
    hand("maxval-huge", "maxval of 23 nines: saturates, above 65535: maxval_out_of_range (netpbm: 'too large to "
         "be processed').", ["maxval-range", "huge-number"],
         b"P6\n1 1\n99999999999999999999999\nABC", detail="maxval_out_of_range"),
    hand("maxval-at-end", "'P6 1 1 70000' at the end of the data: the maxval's terminating whitespace is missing, "
         "so its value is never checked: truncated.", ["truncated", "precedence"],
         b"P6 1 1 70000", detail="truncated"),
    hand("maxval-70000", "'P6 1 1 70000' LF: complete, then 70000 > 65535: maxval_out_of_range.",
         ["maxval-range", "precedence"], b"P6 1 1 70000\n", detail="maxval_out_of_range"),
    hand("maxval-0-at-end", "'P6 1 1 0' at the end of the data: truncated (the 0 is not yet complete).",
         ["truncated", "precedence"], b"P6 1 1 0", detail="truncated"),

    # ---- size limit ---------------------------------------------------------------------
    hand("too-large-product", "4097 x 4096 = 16,781,312 > 2^24 = 16,777,216 pixels: too_large, before any "
         "raster byte is needed.", ["too-large"],
         b"P6\n4097 4096\n255\n", detail="too_large"),
    hand("at-limit-truncated", "4096 x 4096 = 2^24 pixels exactly is allowed; the raster needs 50,331,648 bytes "
         "and there are none: truncated (the length is checked before any allocation).",
         ["too-large", "truncated"], b"P6\n4096 4096\n255\n", detail="truncated"),
    hand("too-large-width", "P5 width 16777217 = 2^24 + 1: too_large at the width.", ["too-large"],
         b"P5\n16777217 1\n255\n", detail="too_large"),
    hand("limit-width-ok", "P5 width 16777216 = 2^24, height 1: allowed; the 2^24-byte raster is missing: "
         "truncated.", ["too-large", "truncated", "gray"], b"P5\n16777216 1\n255\n", detail="truncated"),
    hand("too-large-height", "P3 1 x 16777217: too_large at the height.", ["too-large"],
         b"P3\n1 16777217\n255\n", detail="too_large"),
    hand("too-large-before-maxval", "5000 x 5000 = 25,000,000 > 2^24 and maxval 0: the size is checked when the "
         "height is read, before the maxval: too_large.", ["too-large", "precedence"],
         b"P6\n5000 5000\n0\n", detail="too_large"),
    hand("too-large-huge-digits", "width of 20 nines (beyond 64 bits): saturates: too_large.",
         ["too-large", "huge-number"], b"P6\n99999999999999999999 1\n255\n", detail="too_large"),
    hand("too-large-square-overflow", "65536 x 65536: each side is below 2^24, but the product 2^32 > 2^24 "
         "(and overflows a 32-bit multiplication): too_large.", ["too-large", "huge-number"],
         b"P6\n65536 65536\n255\n", detail="too_large"),

    # ---- samples above maxval -----------------------------------------------------------
    hand("sample-exceeds-p6", "P6 1 x 1, maxval 60, raster 3C 3D 3C: 60 is allowed, 61 > 60: "
         "sample_exceeds_maxval (Pillow clamps; netpbm refuses).", ["sample-exceeds"],
         b"P6\n1 1\n60\n\x3c\x3d\x3c", detail="sample_exceeds_maxval"),
    hand("sample-exceeds-p6-16bit", "P6 maxval 1000, samples 03 E8 = 1000 (ok), 03 E9 = 1001: "
         "sample_exceeds_maxval.", ["sample-exceeds", "sixteen-bit"],
         b"P6\n1 1\n1000\n\x03\xe8\x03\xe9\x00\x00", detail="sample_exceeds_maxval"),
    hand("sample-exceeds-p3", "P3 maxval 255, samples 1 256 3: 256 > 255.", ["sample-exceeds", "plain"],
         b"P3\n1 1\n255\n1 256 3\n", detail="sample_exceeds_maxval"),
    hand("sample-exceeds-p3-huge", "P3 maxval 65535, first sample of 14 nines: saturates, above maxval.",
         ["sample-exceeds", "huge-number", "plain"],
         b"P3\n1 1\n65535\n99999999999999 0 0\n", detail="sample_exceeds_maxval"),
    hand("exceeds-before-later-junk", "P3 2 x 1: the first sample 256 > 255 is found before the bad token 'x' "
         "(samples are checked in order): sample_exceeds_maxval.", ["sample-exceeds", "precedence", "plain"],
         b"P3\n2 1\n255\n256 x\n", detail="sample_exceeds_maxval"),
    hand("junk-before-later-exceeds", "P3 2 x 1: the first sample 'x' is bad before 256 is read: bad_header.",
         ["bad-header", "precedence", "plain"], b"P3\n2 1\n255\nx 256\n", detail="bad_header"),
    hand("p2-sample-exceeds", "P2 maxval 9, samples 9 10: 10 > 9.", ["sample-exceeds", "gray", "plain"],
         b"P2\n2 1\n9\n9 10\n", detail="sample_exceeds_maxval"),

    # ---- truncation ---------------------------------------------------------------------
    hand("empty", "Zero bytes: the magic is missing: truncated.", ["truncated"], b"", detail="truncated"),
    hand("just-p", "The single byte 'P' is a prefix of a magic: truncated.", ["truncated"], b"P", detail="truncated"),
    hand("magic-only", "'P6' and nothing else: the whitespace after the magic is missing: truncated.",
         ["truncated"], b"P6", detail="truncated"),
    hand("width-at-end", "'P6 LF 12': the width's terminating whitespace is missing: truncated.", ["truncated"],
         b"P6\n12", detail="truncated"),
    hand("no-delimiter", "'P6 LF 1 1 LF 255': the single whitespace after maxval is missing: truncated.",
         ["truncated"], b"P6\n1 1\n255", detail="truncated"),
    hand("raster-short", "P6 1 x 1 needs 3 raster bytes, has 'AB': truncated.", ["truncated"],
         b"P6\n1 1\n255\nAB", detail="truncated"),
    hand("raster-short-16bit", "P6 1 x 1 maxval 256 needs 6 raster bytes, has 5: truncated.",
         ["truncated", "sixteen-bit"], b"P6\n1 1\n256\n\x00\x01\x00\x02\x00", detail="truncated"),
    hand("truncated-before-exceeds", "P6 2 x 1 maxval 100 needs 6 bytes, has FF FF FF: the length is checked "
         "before any sample, so truncated, although 255 > 100.", ["truncated", "precedence", "sample-exceeds"],
         b"P6\n2 1\n100\n\xff\xff\xff", detail="truncated"),
    hand("no-final-newline", "P3 '1 2 3' with nothing after the 3: the last sample has no whitespace after it: "
         "truncated. netpbm: 'EOF / read error'; Pillow decodes (1, 2, 3).", ["no-final-newline", "truncated"],
         b"P3\n1 1\n255\n1 2 3", detail="truncated"),
    hand("no-final-newline-p2", "P2 '7' with nothing after it: truncated.", ["no-final-newline", "truncated", "gray"],
         b"P2\n1 1\n9\n7", detail="truncated"),
    hand("p3-missing-sample", "P3 2 x 1 needs 6 samples, has 5: truncated.", ["truncated", "plain"],
         b"P3\n2 1\n255\n1 2 3 4 5\n", detail="truncated"),

    # ---- after the raster ---------------------------------------------------------------
    hand("concatenated-p6", "Two 1 x 1 P6 images back to back: the first, (65, 66, 67), is the result; the "
         "second is not examined (netpbm reads both; Pillow the first).", ["trailing-data"],
         b"P6\n1 1\n255\nABCP6\n1 1\n255\nDEF", expect=img(1, 1, 3, 255, ABC)),
    hand("concatenated-p3", "Two P3 images back to back: the first.", ["trailing-data", "plain"],
         b"P3\n1 1\n255\n1 2 3\nP3\n1 1\n255\n4 5 6\n", expect=img(1, 1, 3, 255, [1, 2, 3])),
    hand("trailing-garbage-p6", "P6 ABC then 00 FF 'junk': not examined.", ["trailing-data"],
         b"P6\n1 1\n255\nABC\x00\xffjunk", expect=img(1, 1, 3, 255, ABC)),
    hand("trailing-garbage-p3", "P3 '1 2 3 4 5 junk#' LF: after the third sample's whitespace nothing is examined.",
         ["trailing-data", "plain"], b"P3\n1 1\n255\n1 2 3 4 5 junk#\n", expect=img(1, 1, 3, 255, [1, 2, 3])),

    # ---- CRLF and the single delimiter --------------------------------------------------
    hand("crlf-p6", "P6 CR LF 1 1 CR LF 255 CR LF AB: the CR after maxval is the single whitespace, so the LF is "
         "the first raster byte: (10, 65, 66) (netpbm and Pillow agree).", ["crlf"],
         b"P6\r\n1 1\r\n255\r\nAB", expect=img(1, 1, 3, 255, [10, 65, 66])),
    hand("crlf-p6-short", "The same header with raster ABC would need the LF plus 'AB'; with only LF 'A' after "
         "the CR: truncated.", ["crlf", "truncated"], b"P6\r\n1 1\r\n255\r\nA", detail="truncated"),
    hand("crlf-p3", "P3 with CR LF line ends: in a plain raster CR and LF are just whitespace.", ["crlf", "plain"],
         b"P3\r\n2 1\r\n255\r\n1 2 3\r\n4 5 6\r\n", expect=img(2, 1, 3, 255, [1, 2, 3, 4, 5, 6])),
    hand("two-newlines-after-maxval", "255 LF LF AB: only the first LF delimits; the second is the first sample, "
         "10.", ["crlf"], b"P6\n1 1\n255\n\nAB", expect=img(1, 1, 3, 255, [10, 65, 66])),

    # ---- the magic ----------------------------------------------------------------------
    hand("magic-p1", "P1 (plain PBM) is not decoded: bad_magic.", ["other-magic", "bad-magic"],
         b"P1\n1 1\n1\n", detail="bad_magic"),
    hand("magic-p4", "P4 (raw PBM): bad_magic.", ["other-magic", "bad-magic"], b"P4\n8 1\n\xff", detail="bad_magic"),
    hand("magic-p7", "P7 (PAM): bad_magic.", ["other-magic", "bad-magic"], b"P7\nWIDTH 1\n", detail="bad_magic"),
    hand("magic-lowercase", "'p6': the first byte must be 'P' (0x50): bad_magic.", ["bad-magic"],
         b"p6\n1 1\n255\nABC", detail="bad_magic"),
    hand("magic-bom", "A UTF-8 byte-order mark EF BB BF before P6: bad_magic.", ["bad-magic"],
         b"\xef\xbb\xbfP6\n1 1\n255\nABC", detail="bad_magic"),
    hand("magic-leading-space", "' P6': whitespace before the magic: bad_magic (the magic is the first two bytes).",
         ["bad-magic"], b" P6 1 1 255\nABC", detail="bad_magic"),
    hand("magic-x", "The single byte 'X': not a prefix of a magic: bad_magic.", ["bad-magic"], b"X",
         detail="bad_magic"),
    hand("magic-pf", "'Pf' (PFM, floating point): bad_magic.", ["other-magic", "bad-magic"],
         b"Pf\n1 1\n-1.0\n", detail="bad_magic"),

    hand("magic-two-bytes-p7", "The two bytes 'P7' and nothing else: two bytes are there, so the magic is "
         "read and refused: bad_magic (truncated only when fewer than two bytes are there).",
         ["other-magic", "bad-magic"], b"P7", detail="bad_magic"),
    hand("colon-after-digits", "P5 SP 1 SP 1 SP 25: LF 0x00: ':' (0x3A) is the byte after '9' in ASCII but not a "
         "digit, so maxval 25 is followed by ':', not whitespace: bad_header.", ["junk-terminator", "bad-header"],
         b"P5 1 1 25:\n\x00", detail="bad_header"),
    hand("plain-long-no-final-newline", "P2 LF 200 SP 1 LF 255 LF, then 199 times '7 ' and a last '7' with no "
         "whitespace after it, 412 bytes in all: the data ends right after the 200th number: truncated. (Long "
         "enough that offsets are not small integers.)", ["plain", "gray", "no-final-newline", "truncated"],
         b"P2\n200 1\n255\n" + b"7 " * 199 + b"7", detail="truncated"),
    hand("plain-long-comment-to-end", "P2 LF 200 SP 1 LF 255 LF, 150 times '7 ', then '# the rest is gone' "
         "with no line end: the comment runs to the end of the data after 150 of the 200 samples: truncated.",
         ["plain", "gray", "comment", "truncated"],
         b"P2\n200 1\n255\n" + b"7 " * 150 + b"# the rest is gone", detail="truncated"),

    # ---- the data argument --------------------------------------------------------------
    hand("base64-empty", "data \"\" is zero bytes: malformed, truncated.", ["base64", "truncated"],
         args={"data": ""}, detail="truncated"),
    hand("base64-canonical-a", "data \"QQ==\" is the one byte 'A' (0x41): bad_magic.", ["base64", "bad-magic"],
         args={"data": "QQ=="}, detail="bad_magic"),
    hand("base64-noncanonical", "data \"QR==\": 'R' leaves the unused low bits non-zero (RFC 4648 3.5): "
         "invalid_argument.", ["base64"], args={"data": "QR=="}, invalid=True),
    hand("base64-missing-padding", "data \"UDY\" (P6 without its padding): invalid_argument.", ["base64"],
         args={"data": "UDY"}, invalid=True),
    hand("base64-bad-character", "data \"UDYK*A==\": '*' is not in the alphabet: invalid_argument.", ["base64"],
         args={"data": "UDYK*A=="}, invalid=True),
    hand("base64-line-break", "data \"UDYK\\nMSAx\": a line break inside: invalid_argument.", ["base64"],
         args={"data": "UDYK\nMSAx"}, invalid=True),
    hand("base64-urlsafe", "data \"-_-_\": the URL-safe alphabet: invalid_argument.", ["base64"],
         args={"data": "-_-_"}, invalid=True),
    hand("base64-padding-inside", "data \"QQ==QQ==\": padding before the end: invalid_argument.", ["base64"],
         args={"data": "QQ==QQ=="}, invalid=True),
    hand("base64-not-a-string", "data 123: not a string: invalid_argument.", ["base64"],
         args={"data": 123}, invalid=True),
    hand("base64-null", "data null: invalid_argument.", ["base64"], args={"data": None}, invalid=True),
    hand("data-missing", "No data argument: invalid_argument.", ["base64"], args={}, invalid=True),
]

ALL = CASES
