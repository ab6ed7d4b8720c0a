#!/usr/bin/python3
"""Mutates a valid reward case as a careless user would and checks that every
mutation is refused with exit 2 and a message naming the mutated key path (or
the object holding it): an unknown key at every level, every value of the
wrong type, non-finite numbers, negative values where only non-negative ones
make sense, required keys removed, a key given twice. The unmutated case must
still be accepted, and so must removing an optional key.

    reward_case_mutations.py INFOSCHED CASE.json WORK_DIR
"""
import copy
import json
import os
import re
import subprocess
import sys

import outcome

# Keys with a default (plugin parameters and settings included).
OPTIONAL = {"process_noise", "seed", "params", "sensor", "setting", "velocity", "weight", "existence",
            "alpha", "sigma_deg", "orientation_deg"}
NON_NEGATIVE = {"lookahead_s", "process_noise", "weight", "probability", "seed", "sensor", "sigma_deg", "alpha"}


def walk(node, path=""):
    """(path, parent, key, value) for every value in the tree."""
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else []
    for key, value in items:
        child = f"{path}.{key}" if isinstance(key, str) and path else key if isinstance(key, str) else f"{path}[{key}]"
        yield child, node, key, value
        yield from walk(value, child)


def mutations(case):
    # An unknown key in every object (the top level included).
    objects = [("", case)] + [(p, v) for p, _, _, v in walk(case) if isinstance(v, dict)]
    for i, (path, _) in enumerate(objects):
        m = copy.deepcopy(case)
        target = m if path == "" else [v for p, _, _, v in walk(m) if p == path][0]
        target["colour_typo"] = 1
        yield f"unknown key in '{path or 'top level'}'", m, f"{path}.colour_typo" if path else "colour_typo", None
    for path, _, key, value in list(walk(case)):
        def mutated(new_value):
            m = copy.deepcopy(case)
            for p, parent, k, _ in walk(m):
                if p == path:
                    parent[k] = new_value
                    return m
        if isinstance(value, bool) or value is None:
            continue
        if isinstance(value, (int, float)):
            yield f"{path}: a string", mutated("x"), path, None
            yield f"{path}: a list", mutated([1]), path, None
            yield f"{path}: an object", mutated({"a": 1}), path, None
            yield f"{path}: infinite", mutated("__INF__"), path, "1e400"
            yield f"{path}: NaN", mutated("__INF__"), path, ".nan"
            if isinstance(key, str) and key in NON_NEGATIVE:
                yield f"{path}: negative", mutated(-1e300), path, None
        elif isinstance(value, str):
            yield f"{path}: a number", mutated(5), path, None
            yield f"{path}: a list", mutated(["aoa"]), path, None
        elif isinstance(value, list):
            yield f"{path}: an object", mutated({"a": 1}), path, None
            yield f"{path}: a string", mutated("x"), path, None
        elif isinstance(value, dict):
            yield f"{path}: a list", mutated([1]), path, None
            yield f"{path}: a string", mutated("x"), path, None
        if isinstance(key, str) and key not in OPTIONAL:
            m = copy.deepcopy(case)
            for p, parent, k, _ in walk(m):
                if p == path:
                    del parent[k]
                    break
            yield f"{path}: removed", m, path, None


def reported_path(message):
    """The key path of 'file:line:col: path: problem'."""
    match = re.search(r"\.json:\d+:\d+: ([^:]*): ", message)
    return match.group(1) if match else None


def main(infosched, case_file, work):
    os.makedirs(work, exist_ok=True)
    case = json.load(open(case_file))
    out = os.path.join(work, "case.json")

    def run(text):
        with open(out, "w") as f:
            f.write(text)
        return subprocess.run([infosched, "reward", out], capture_output=True, text=True)

    assert run(json.dumps(case)).returncode == 0, "the unmutated case must be accepted"
    for key in sorted(OPTIONAL & {p.split(".")[-1] for p, *_ in walk(case)}):
        m = copy.deepcopy(case)
        for p, parent, k, _ in list(walk(m)):
            # (a setting is only valid for the sensor it names)
            if isinstance(k, str) and k == key and k in parent and not (k == "sensor" and "setting" in parent):
                del parent[k]
        r = run(json.dumps(m))
        assert r.returncode == 0, f"removing optional '{key}' must be accepted: {r.stderr}"

    failures, count = [], 0
    for what, m, path, literal in mutations(case):
        text = json.dumps(m)
        if literal:
            text = text.replace('"__INF__"', literal)
        r = run(text)
        count += 1
        got = reported_path(r.stderr)
        ok = r.returncode == 2 and got is not None and (path.startswith(got) or path == "") and "Traceback" not in r.stderr
        if not ok:
            failures.append(f"{what}: exit {r.returncode}, {(r.stderr or r.stdout).strip()[:300]}")
    # A key given twice.
    text = json.dumps(case)
    r = run(text.replace('"lookahead_s":', '"lookahead_s": 1, "lookahead_s":', 1))
    count += 1
    if r.returncode != 2 or "twice" not in r.stderr:
        failures.append(f"duplicate key: exit {r.returncode}, {r.stderr.strip()[:300]}")
    return outcome.report(count, "mutations", "refused with exit 2 and the key path", failures, "NOT REFUSED")


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
