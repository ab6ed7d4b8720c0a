#!/usr/bin/python3
"""Runs the registered studies (scripts/studies.yaml) and writes their pages
of docs/data: `scripts/study.py list`, `scripts/study.py run NAME`; see
python/infosched_tools/studies.py."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))

from infosched_tools.studies import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
