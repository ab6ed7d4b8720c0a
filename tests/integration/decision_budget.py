#!/usr/bin/python3
"""A policy's decision budget (decision_budget_evaluations, decision_budget_ms)
in a run and in `serve`:
1. a budget that never binds changes nothing, byte for byte;
2. a tight evaluations budget stops decisions short (summary.json's
   budget_cuts), changes what the policy does, and does so the same way in
   every run;
3. in `serve`, a wall-clock budget of no time at all cuts every decision that
   has a belief to score, and the reply says so.

usage: decision_budget.py INFOSCHED CONFIG POLICY OUTDIR"""
import json
import os
import subprocess
import sys


def run(infosched, config, out, *sets):
    args = [infosched, "run", config, "--runs", "4", "--no-plot", "--out", out]
    for s in sets:
        args += ["--set", s]
    done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {done.returncode}\n{done.stdout}{done.stderr}")
    with open(os.path.join(out, "runs.csv")) as f:
        runs = f.read()
    with open(os.path.join(out, "summary.json")) as f:
        return runs, json.load(f)


def main():
    infosched, config, policy, out = sys.argv[1:5]
    failures = []
    key = f"policies[{policy}].decision_budget_evaluations"
    plain, _ = run(infosched, config, os.path.join(out, "plain"))
    loose, _ = run(infosched, config, os.path.join(out, "loose"), f"{key}=1000000000")
    if loose != plain:
        failures.append("a budget that never binds changed the run")
    tight, summary = run(infosched, config, os.path.join(out, "tight"), f"{key}=5")
    again, _ = run(infosched, config, os.path.join(out, "tight_again"), f"{key}=5")
    cuts = next(p for p in summary["policies"] if p["name"] == policy)["budget_cuts"]
    others = [p["budget_cuts"] for p in summary["policies"] if p["name"] != policy]
    print(f"5 evaluations a decision: {cuts} decisions cut short over 4 realisations")
    if cuts <= 0 or any(others):
        failures.append(f"budget_cuts {cuts} for {policy}, {others} for the others")
    if tight == plain:
        failures.append("a budget of 5 evaluations changed nothing")
    if tight != again:
        failures.append("the same evaluations budget gave another run")

    # serve with no time at all per decision: a config with the key set.
    with open(config) as f:
        text = f.read()
    marker = f"  - name: {policy}"
    at = text.index(marker)
    end = text.index("\n", at) + 1
    live = os.path.join(out, "live.yaml")
    with open(live, "w") as f:
        f.write(text[:end] + "    decision_budget_ms: 0.000001\n" + text[end:])
    stream = [json.dumps({"type": "decide", "time_s": 0.0}),
              json.dumps({"type": "decide", "time_s": 1.0})]
    done = subprocess.run([infosched, "serve", live, "--policy", policy], input="\n".join(stream) + "\n",
                          capture_output=True, text=True)
    replies = [json.loads(r) for r in done.stdout.splitlines()]
    if done.returncode != 0 or len(replies) != 2 or not all(r.get("budget_cut") is True for r in replies):
        failures.append(f"serve with no time per decision: exit {done.returncode}, replies {replies} {done.stderr}")
    if failures:
        sys.exit("decision budget: " + "; ".join(failures))
    print("decision budget: loose changes nothing, tight cuts the same way every run, serve says when it cut")


if __name__ == "__main__":
    main()
