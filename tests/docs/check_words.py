#!/usr/bin/env python3
"""The documentation, configs and code describe what the software is, not how
it was made. Fails, naming file and line, on the words of the making in
README, CHANGELOG, docs/, configs and the sources: work sessions, numbered
issues, a spec outside the repository, dated diary entries, "this tree".

    check_words.py ROOT
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report import report  # noqa: E402

# (pattern, what it is); each a whole word, any case unless it says otherwise.
RULES = [
    (re.compile(r"\bsessions?\b", re.I), "a work session"),
    (re.compile(r"\bissues? #?\d+", re.I), "a numbered issue"),
    (re.compile(r"\bSPEC\b"), "a spec outside the repository (cite the paper's sections)"),
    (re.compile(r"shared/(design|reference)"), "a file outside the repository"),
    (re.compile(r"\bthis tree\b", re.I), "\"this tree\""),
]
DATE = (re.compile(r"\b20\d\d-[01]\d-[0-3]\d\b"), "a date (history belongs to git and the changelog)")

TEXT = (".md", ".yaml", ".yml", ".txt")
SOURCE = (".hpp", ".cpp", ".h", ".py", ".sh", ".cmake")
# Where: the front page, the guides and their generated data, the configs,
# and every source and build file of the product, its tests and its scripts.
TREES = ["docs", "configs", "framework", "plugins", "python", "examples", "bench", "tests", "scripts", "cmake", ".ci"]
FILES = ["README.md", "CHANGELOG.md", "CMakeLists.txt", "CMakePresets.json"]
# Generated output that carries its own run's timestamp.
DATES_ALLOWED = {os.path.join("docs", "data", "benchmarks.txt")}
THIS_FILE = os.path.join("tests", "docs", "check_words.py")


def files(root):
    for name in FILES:
        if os.path.exists(os.path.join(root, name)):
            yield name
    for tree in TREES:
        for folder, dirs, names in os.walk(os.path.join(root, tree)):
            dirs[:] = [d for d in dirs if not d.startswith(".") and d not in ("__pycache__",)]
            for name in names:
                if name.endswith(TEXT + SOURCE) or name in ("CMakeLists.txt", "run"):
                    yield os.path.relpath(os.path.join(folder, name), root)


def main(root):
    problems = []
    for rel in sorted(set(files(root))):
        if rel == THIS_FILE:
            continue
        rules = RULES + ([] if rel in DATES_ALLOWED else [DATE])
        with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, 1):
                for pattern, what in rules:
                    found = pattern.search(line)
                    if found:
                        problems.append(f"{rel}:{number}: {what}: \"{found.group(0)}\"")
    return report(problems, "words of the making; say what the software is and does instead")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
