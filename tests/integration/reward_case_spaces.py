#!/usr/bin/python3
"""`infosched reward` with per-platform action spaces, top_k, platforms that
take no measurement and the covariance shorthands: each against the same case
written out in full, which must give the same doubles.

    reward_case_spaces.py INFOSCHED WORK_DIR
"""
import copy
import itertools
import json
import os
import subprocess
import sys

BIN, WORK = sys.argv[1], sys.argv[2]
os.makedirs(WORK, exist_ok=True)
COV = [[900, 0, 0, 0], [0, 25, 0, 0], [0, 0, 400, 0], [0, 0, 0, 16]]
BASE = {
    "reward": {"plugin": "renyi", "params": {"alpha": 0.5}},
    "lookahead_s": 2,
    "process_noise": 1,
    "belief": {"hypotheses": [{"probability": 1, "targets": [
        {"components": [{"weight": 1, "mean": [2000, 10, 1500, -5], "covariance": COV}]},
        {"components": [{"weight": 1, "mean": [-800, 0, 2500, 8], "covariance": COV}]}]}]},
    "platforms": [
        {"position": [0, 0], "max_speed_mps": 30, "sensors": [{"plugin": "aoa"}, {"plugin": "tdoa"}]},
        {"position": [500, -300], "sensors": [{"plugin": "aoa", "params": {"sigma_deg": 2}}]},
    ],
}
failures = []


def reward(case, name, expect_ok=True):
    path = os.path.join(WORK, name + ".json")
    with open(path, "w") as f:
        json.dump(case, f)
    r = subprocess.run([BIN, "reward", path], capture_output=True, text=True)
    if expect_ok != (r.returncode == 0):
        failures.append(f"{name}: exit {r.returncode}: {r.stderr.strip()}")
        return None
    return json.loads(r.stdout) if expect_ok else r.stderr


def check(condition, what):
    if not condition:
        failures.append(what)


# 1. The product of per-platform spaces equals the joint actions written out,
#    in order (the last platform varying fastest).
spaces = copy.deepcopy(BASE)
spaces["action_spaces"] = [
    {"sensors": [0, 1], "settings": {"tdoa": {"orientation_deg": [0, 90]}}, "velocities": {"directions": 4, "speeds": 1}},
    {"velocities": [[0, 0], [20, 0]]},
]
spaces["top_k"] = 3
grid = [[0, 0], [0, 30], [-30, 0], [0, -30], [30, 0]]  # still, then headings 90, 180, 270, 360 deg
first = [{"sensor": 0, "velocity": v} for v in grid] + \
        [{"sensor": 1, "setting": {"orientation_deg": o}, "velocity": v} for o in (0, 90) for v in grid]
second = [{"velocity": [0, 0]}, {"velocity": [20, 0]}]
explicit = copy.deepcopy(BASE)
explicit["actions"] = [[a, b] for a, b in itertools.product(first, second)]
by_space, by_list = reward(spaces, "spaces"), reward(explicit, "explicit")
if by_space and by_list:
    check(len(by_space["rewards"]) == 30, f"spaces: {len(by_space['rewards'])} joint actions, expected 30")
    # The velocity grid is computed, not typed: equal to rounding, in the same order.
    close = all(abs(a - b) <= 1e-12 * max(1.0, abs(b)) for a, b in zip(by_space["rewards"], by_list["rewards"]))
    check(close, "the product of the action spaces differs from the joint actions written out")
    # 2. top_k: highest first, each with its index, reward and action.
    top = by_space["top"]
    values = by_space["rewards"]
    order = sorted(range(len(values)), key=lambda i: (-values[i], i))[:3]
    check([t["index"] for t in top] == order, f"top_k order {[t['index'] for t in top]}, expected {order}")
    check([t["reward"] for t in top] == [values[i] for i in order], "top_k rewards differ from the rewards")
    check(all(len(t["action"]) == 2 and t["action"][0]["plugin"] in ("aoa", "tdoa") for t in top),
          "top_k actions do not name each platform's sensor")

# 3. A platform that takes no measurement (null) adds nothing: the same as the
#    case without that platform.
silent = copy.deepcopy(BASE)
silent["actions"] = [[{"sensor": 0}, None], [None, None]]
alone = copy.deepcopy(BASE)
alone["platforms"] = alone["platforms"][:1]
alone["actions"] = [[{"sensor": 0}]]
s, a = reward(silent, "silent"), reward(alone, "alone")
if s and a:
    check(s["rewards"][0] == a["rewards"][0], f"a silent platform changed the reward: {s['rewards'][0]} vs {a['rewards'][0]}")
    check(s["rewards"][1] == 0.0, "a joint action without measurements must be worth 0")
silent_space = copy.deepcopy(BASE)
silent_space["action_spaces"] = [{"sensors": [0]}, None]
ss = reward(silent_space, "silent_space")
if ss and a:
    check(ss["rewards"] == a["rewards"], "a null action space must mean no measurement")

# 4. Covariance shorthands: std and variance give the same doubles as the matrix.
full = copy.deepcopy(BASE)
full["actions"] = [[{"sensor": 0}, {"sensor": 0}], [{"sensor": 1, "setting": {"orientation_deg": 40}}, None]]
full_r = reward(full, "full")
for key, diagonal in (("std", [30, 5, 20, 4]), ("variance", [900, 25, 400, 16])):
    short = copy.deepcopy(full)
    for target in short["belief"]["hypotheses"][0]["targets"]:
        component = target["components"][0]
        del component["covariance"]
        component[key] = diagonal
    r = reward(short, key)
    if r and full_r:
        check(r["rewards"] == full_r["rewards"], f"{key} shorthand differs from the full covariance")

# 5. Clear errors.
both = copy.deepcopy(full)
both["belief"]["hypotheses"][0]["targets"][0]["components"][0]["std"] = [1, 1, 1, 1]
err = reward(both, "both_covariances", expect_ok=False)
check(err is not None and "give exactly one of covariance" in err, f"covariance and std together: {err}")
no_speed = copy.deepcopy(BASE)
no_speed["action_spaces"] = [{"sensors": [0]}, {"velocities": {"directions": 4}}]
err = reward(no_speed, "grid_without_max_speed", expect_ok=False)
check(err is not None and "max_speed_mps" in err and "action_spaces[1].velocities" in err,
      f"a velocity grid without max_speed_mps: {err}")
neither = copy.deepcopy(BASE)
err = reward(neither, "no_actions", expect_ok=False)
check(err is not None and "missing required key 'actions'" in err and "action_spaces" in err, f"no actions: {err}")
bad_setting_sensor = copy.deepcopy(BASE)
bad_setting_sensor["action_spaces"] = [{"settings": {"tdao": {"orientation_deg": [0]}}}, None]
err = reward(bad_setting_sensor, "misspelt_sensor", expect_ok=False)
check(err is not None and "settings.tdao" in err and "aoa, tdoa" in err, f"a misspelt sensor in settings: {err}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("reward case spaces: all checks passed")
