"""cgref: the Python reference implementation of cgspec.

The library modules (clip, ...) hold the algorithms of the spec, one function per spec
section, with no I/O. `cgref.wire` converts protocol JSON to and from library types;
`cgref.protocol` speaks protocol v1 on stdin/stdout; `python -m cgref.driver` runs it.
"""

__version__ = "0.1.0"
