#!/usr/bin/python3
"""docs/architecture.md's layer inventory (the indented block under
"## Layers") names every directory of framework/include/infosched and every
header in it, by its file name (snake_case) or its main type (CamelCase), in
that directory's entry, and every header of the application layer
(framework/app) in its entry; and every directory it names exists. So the
inventory cannot go stale as headers come and go.

    check_inventory.py SOURCE_DIR
"""
import os
import re
import sys


def camel(name):
    return "".join(part.capitalize() for part in name.split("_"))


def inventory(doc):
    text = open(doc).read()
    block = text.split("## Layers", 1)[1]
    lines = []
    for line in block.splitlines()[1:]:
        if line.startswith("## "):
            break
        if line.startswith("    "):
            lines.append(line)
    entries = {}
    current = None
    for line in lines:
        m = re.match(r"^      ([a-z_]+)/", line)
        if m:
            current = m.group(1)
            entries[current] = line[len(m.group(0)):]
            continue
        m = re.match(r"^      ([a-z_]+\.hpp)", line)
        if m:
            current = None
            entries[m.group(1)] = line
            continue
        m = re.match(r"^    (framework/app)/", line)
        if m:
            current = m.group(1)
            entries[current] = line[len(m.group(0)):]
            continue
        if re.match(r"^    \S", line):
            current = None
            continue
        if current is not None:
            entries[current] += " " + line.strip()
    return entries


def main(argv):
    root = argv[1]
    include = os.path.join(root, "framework/include/infosched")
    entries = inventory(os.path.join(root, "docs/architecture.md"))
    problems = []
    for name in sorted(os.listdir(include)):
        path = os.path.join(include, name)
        if os.path.isfile(path):
            if name not in entries:
                problems.append(f"{name}: not in the inventory")
            continue
        if name not in entries:
            problems.append(f"{name}/: not in the inventory")
            continue
        words = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", entries[name]))
        for dirpath, _, files in os.walk(path):
            for f in sorted(files):
                if not f.endswith(".hpp"):
                    continue
                base = f[:-4]
                sub = os.path.relpath(dirpath, path)
                if base in words or camel(base) in words or (sub != "." and sub.split(os.sep)[0] in words):
                    continue
                problems.append(f"{name}/{'' if sub == '.' else sub + '/'}{f}: not named in the {name}/ entry")
    app = os.path.join(root, "framework/app/include/infosched/app")
    app_words = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", entries.get("framework/app", "")))
    for f in sorted(os.listdir(app)):
        if f.endswith(".hpp") and f[:-4] not in app_words and camel(f[:-4]) not in app_words:
            problems.append(f"framework/app: {f} not named in its entry")
    for name in entries:
        if name == "framework/app":
            continue
        if not name.endswith(".hpp") and not os.path.isdir(os.path.join(include, name)):
            problems.append(f"{name}/: in the inventory but not in framework/include/infosched")
    for p in problems:
        print("inventory: " + p)
    if not problems:
        print(f"the inventory names every one of the {len(entries)} entries' headers")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
