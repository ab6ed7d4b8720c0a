#!/usr/bin/env python3
"""Writes the code blocks of a Markdown guide that are marked
`<!-- compiled: NAME -->` (the line before the fence) to OUTDIR/NAME, so the
build compiles and tests what the guide shows. Files are rewritten only when
their text changes, so an unchanged guide does not trigger a rebuild.

usage: extract_snippets.py GUIDE.md OUTDIR
"""
import pathlib
import re
import sys


def snippets(text):
    lines = text.splitlines()
    out = {}
    i = 0
    while i < len(lines):
        m = re.fullmatch(r"<!-- compiled: ([\w.-]+) -->", lines[i].strip())
        if m:
            if i + 1 >= len(lines) or not lines[i + 1].startswith("```"):
                sys.exit(f"line {i + 1}: '{m.group(1)}' must be followed by a code fence")
            end = i + 2
            while end < len(lines) and not lines[end].startswith("```"):
                end += 1
            if end == len(lines):
                sys.exit(f"line {i + 2}: code block of '{m.group(1)}' is not closed")
            if m.group(1) in out:
                sys.exit(f"line {i + 1}: '{m.group(1)}' is marked twice")
            out[m.group(1)] = "\n".join(lines[i + 2:end]) + "\n"
            i = end
        i += 1
    return out


def main():
    guide, outdir = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    found = snippets(guide.read_text())
    if not found:
        sys.exit(f"{guide}: no block marked <!-- compiled: NAME -->")
    outdir.mkdir(parents=True, exist_ok=True)
    for name, code in found.items():
        target = outdir / name
        header = f"// Extracted from {guide.name} by scripts/extract_snippets.py; edit the guide.\n"
        if not target.exists() or target.read_text() != header + code:
            target.write_text(header + code)
    print(" ".join(sorted(found)))


if __name__ == "__main__":
    main()
