#!/usr/bin/env python3
"""Every measured figure the results and performance pages quote comes from
a generated table: each number with a decimal point or a sign in
docs/results.md and docs/performance.md (outside code) must appear in some
file of docs/data/ or tests/references/, or be a parameter of a config in
configs/. Fails naming the page, the line and the figure.

    check_figures.py ROOT
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report import report  # noqa: E402

PAGES = [os.path.join("docs", "results.md"), os.path.join("docs", "performance.md")]
SOURCES = [os.path.join("docs", "data"), os.path.join("tests", "references"), "configs"]
# A figure: an optional sign, digits, a decimal part; or a signed integer
# (a paired difference such as -1366).
FIGURE = re.compile(r"(?<![\w.])[-−]?\d+\.\d+(?![\w.])|(?<![\w.])[-−]\d+(?![\w.])")


def normalised(text):
    return text.replace("−", "-").replace("\u2009", "").replace("\u202f", "")


def without_code(line):
    return re.sub(r"`[^`]*`", "", line)


def figures_of(text):
    return set(m.group(0) for m in FIGURE.finditer(normalised(text)))


def main(root):
    known = set()
    for source in SOURCES:
        for folder, _, names in os.walk(os.path.join(root, source)):
            for name in names:
                with open(os.path.join(folder, name), encoding="utf-8", errors="replace") as f:
                    known |= figures_of(f.read())
    problems = []
    for page in PAGES:
        fenced = False
        with open(os.path.join(root, page), encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                if line.startswith("```"):
                    fenced = not fenced
                    continue
                if fenced:
                    continue
                for figure in sorted(figures_of(without_code(line))):
                    if figure not in known:
                        problems.append(f"{page}:{number}: {figure} is in no table of docs/data or tests/references")
    return report(problems, "figures not from a generated table")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
