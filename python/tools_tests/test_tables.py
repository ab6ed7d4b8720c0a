"""The tables against hand-made run folders: every figure is computed here
independently from the same numbers."""
import csv
import json
import statistics

import pytest

from infosched_tools import compare, pages, tables


def write_run(folder, policies, rows):
    folder.mkdir(parents=True)
    (folder / "summary.json").write_text(json.dumps({"config": "c.yaml", "runs": len(rows) // len(policies),
                                                     "seed": 1, "wall_s": 2.5, "threads": 2,
                                                     "policies": policies}))
    with open(folder / "runs.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["realisation", "policy", "mean_squared_position_error_m2", "nees_mean",
                                          "gospa_m"])
        w.writeheader()
        w.writerows(rows)


def policy(name, **figures):
    base = {"name": name, "rms_over_pcrlb_paired": 1.0, "nees_mean": 4.0, "rms_position_m": 10.0, "gospa_m": 20.0,
            "final_cardinality_correct": 1.0}
    return {**base, **figures}


def test_nees_spread_gives_the_mean_median_largest_and_the_mean_without_them(tmp_path):
    values = [1, 2, 3, 4, 5, 6, 7, 100]
    path = tmp_path / "runs.csv"
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["realisation", "policy", "nees_mean"])
        w.writeheader()
        w.writerows({"realisation": i, "policy": "p", "nees_mean": v} for i, v in enumerate(values))
        w.writerow({"realisation": 8, "policy": "p", "nees_mean": ""})  # a realisation without a track
    row = tables.nees_spread(str(path)).splitlines()[2]
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[:4] == ["p", "8", f"{statistics.fmean(values):.2f}", f"{statistics.median(values):.2f}"]
    assert cells[4] == "7: 100, 6: 7, 5: 6, 4: 5, 3: 4"
    assert cells[5] == f"{statistics.fmean([1, 2, 3]):.2f}"


def test_the_paired_comparison_differences_each_realisation(tmp_path):
    base_rows = [{"realisation": r, "policy": "p", "mean_squared_position_error_m2": m, "nees_mean": 2, "gospa_m": 1}
                 for r, m in enumerate([10.0, 20.0, 30.0])]
    new_rows = [{**row, "mean_squared_position_error_m2": m}
                for row, m in zip(base_rows, [10.0, 26.0, 33.0])]
    write_run(tmp_path / "base", [policy("p")], base_rows)
    write_run(tmp_path / "new", [policy("p", rms_position_m=11.0)], new_rows)
    text = pages.paired_comparison(str(tmp_path / "base"), str(tmp_path / "new"), "case")
    row = next(line for line in text.splitlines() if line.startswith("| p |"))
    diff = [0.0, 6.0, 3.0]
    half = 1.96 * statistics.stdev(diff) / 3 ** 0.5
    assert f"+{statistics.fmean(diff):.1f} ± {half:.1f}" in row
    assert "| 2 / 3 |" in row and "10.00 → 11.00" in row


def test_the_variants_table_has_a_row_per_variant_and_policy(tmp_path):
    sweep = tmp_path / "sweep"
    for variant, nees in (("a", 3.0), ("b", 5.0)):
        write_run(sweep / variant, [policy("p", nees_mean=nees, track_breaks_per_run=0.5)],
                  [{"realisation": 0, "policy": "p", "mean_squared_position_error_m2": 1, "nees_mean": 1,
                    "gospa_m": 1}])
    with open(sweep / "sweep.csv", "w") as f:
        f.write("point,variant,policy\na,a,p\nb,b,p\n")
    lines = tables.variants_table(str(sweep), "t").splitlines()
    assert lines[4].startswith("| a | p | 1.00 | 3.00 |") and lines[5].startswith("| b | p | 1.00 | 5.00 |")
    assert lines[4].endswith("| 0.50 | 2.5 |")


def test_outputs_comparison_ignores_timing_fields_only():
    a = {"wall_s": 1, "policies": [{"name": "p", "decision_time_us": {"median": 3}, "rms": 2.0}]}
    b = {"wall_s": 9, "policies": [{"name": "p", "decision_time_us": {"median": 7}, "rms": 2.0}]}
    assert compare.without_timing(a) == compare.without_timing(b)
    b["policies"][0]["rms"] = 2.5
    assert compare.without_timing(a) != compare.without_timing(b)


@pytest.mark.parametrize("value, text", [(True, "true"), (0, "0"), ([1, 2], "[1, 2]"), ("branch", "branch")])
def test_registry_values_become_the_yaml_the_command_line_takes(value, text):
    from infosched_tools.studies import yaml_value
    assert yaml_value(value) == text
