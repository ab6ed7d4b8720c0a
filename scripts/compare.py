#!/usr/bin/python3
"""Two builds, or two option sets of one build, on the same seeds: tracking
figures paired per realisation (metrics), byte-for-byte outputs (outputs),
benchmarks run alternately (benchmarks); see
python/infosched_tools/compare.py."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))

from infosched_tools.compare import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
