#!/usr/bin/python3
"""The framework's directories form layers: a directory includes only those
below it. Reads every #include "infosched/DIR/..." of the sources and fails,
naming the file, where

  - the directories under framework/ include one another in a cycle;
  - tracking includes reward (the tracker's output type lives in belief/,
    below both);
  - the Python module or the application layer (framework/app) includes
    framework/cli (the command line and the Python module are front-ends
    over the application layer);
  - a plugin includes tracking (plugins see the SDK's interfaces, not the
    tracker).

KNOWN lists the inclusions that still break a rule, each with its file; the
test also fails when one of them is gone, so that the list only shrinks.

    layers.py SOURCE_DIR
"""
import os
import re
import sys

INCLUDE = re.compile(r'#include\s+"([^"]+)"')

# (rule, file) pairs that break a rule today.
KNOWN = set()


def layer_of(path):
    m = re.match(r"framework/(?:include/infosched|src)/([a-z_]+)/", path)
    if m:
        return m.group(1)
    if path.startswith("framework/app/"):
        return "app"
    if path.startswith("framework/cli/"):
        return "cli"
    return None


def sources(root, top):
    for folder, _, files in os.walk(os.path.join(root, top)):
        for name in files:
            if name.endswith((".cpp", ".hpp", ".txt")):
                path = os.path.join(folder, name)
                yield os.path.relpath(path, root), open(path, encoding="utf-8").read()


def included_layers(text):
    for target in INCLUDE.findall(text):
        m = re.match(r"infosched/([a-z_]+)/", target)
        if m:
            yield m.group(1)


def cycle(edges):
    """A cycle among the layers, as a list, or None."""
    state = {}

    def visit(node, path):
        state[node] = "open"
        for nxt in sorted(edges.get(node, ())):
            if state.get(nxt) == "open":
                return path[path.index(nxt):] + [nxt] if nxt in path else path + [nxt]
            if nxt not in state:
                found = visit(nxt, path + [nxt])
                if found:
                    return found
        state[node] = "done"
        return None

    for start in sorted(edges):
        if start not in state:
            found = visit(start, [start])
            if found:
                return found
    return None


def main(root):
    edges, where, broken = {}, {}, set()
    for path, text in sources(root, "framework"):
        layer = layer_of(path)
        if layer is None or layer == "cli":
            continue
        for other in included_layers(text):
            if other != layer:
                edges.setdefault(layer, set()).add(other)
                where.setdefault((layer, other), path)
                if layer == "tracking" and other == "reward":
                    broken.add(("tracking includes reward", path))
    for path, text in sources(root, os.path.join("framework", "app")):
        if "framework/cli" in text or 'include "commands.hpp"' in text or "cli::" in text:
            broken.add(("app includes cli", path))
    for path, text in sources(root, "python"):
        if "framework/cli" in text or 'include "commands.hpp"' in text or "cli::" in text:
            broken.add(("python includes cli", path))
    for path, text in sources(root, "plugins"):
        if "tracking" in set(included_layers(text)):
            broken.add(("plugins include tracking", path))
    problems = []
    found = cycle(edges)
    if found:
        steps = [f"{a} -> {b} ({where[(a, b)]})" for a, b in zip(found, found[1:])]
        problems.append("the layers include one another in a cycle: " + "; ".join(steps))
    for rule, path in sorted(broken - KNOWN):
        problems.append(f"{path}: {rule}")
    for rule, path in sorted(KNOWN - broken):
        problems.append(f"{path} no longer breaks '{rule}': remove it from KNOWN in {__file__}")
    for p in problems:
        print("layers: " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
