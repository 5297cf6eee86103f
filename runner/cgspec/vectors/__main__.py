"""`python -m cgspec.vectors [AREA ...]`: regenerate the vector files of every area, or of those named."""

import sys

from . import AREAS, generate

if __name__ == "__main__":
    generate(sys.argv[1:] or AREAS)
