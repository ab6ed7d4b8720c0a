#!/usr/bin/python3
"""Checks figures in a run's summary.json.

    check_summary.py DIR POLICY KEY OP VALUE [POLICY KEY OP VALUE ...]   (OP: < <= > >=)

KEY may be a dotted path into the policy's entry (paired_vs_random.all.gospa_difference_m).
"""
import json
import operator
import sys

OPS = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge}


def main(argv):
    with open(f"{argv[1]}/summary.json") as f:
        summary = json.load(f)
    policies = {p["name"]: p for p in summary["policies"]}
    failed = False
    for i in range(2, len(argv), 4):
        name, key, op, value = argv[i:i + 4]
        got = policies[name]
        for part in key.split("."):
            got = got[part]
        ok = got is not None and OPS[op](got, float(value))
        print(f"{'ok  ' if ok else 'FAIL'} {name}.{key} = {got} (want {op} {value})")
        failed = failed or not ok
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
