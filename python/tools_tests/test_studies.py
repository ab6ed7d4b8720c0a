"""The study registry and its driver: every registered study resolves, every
page of docs/data belongs to one, a bad registry is refused naming the key,
and a quick look runs a real study end to end without touching docs/data."""
import os
import subprocess
import sys

import pytest
import yaml

from infosched_tools import pages, studies

ROOT = studies.ROOT


def test_every_registered_study_resolves_to_existing_configs_and_a_page_function():
    registry = studies.load_registry()
    for name, entry in registry.items():
        study = studies.Study(name, entry, "/nonexistent")
        assert study.steps, name
        assert entry["page"].startswith("docs/data/"), name
        for step in study.steps:
            if step.kind in ("sweep", "run"):
                assert os.path.isfile(os.path.join(ROOT, step.target)), (name, step.target)


def test_every_page_of_docs_data_is_written_by_a_registered_study():
    pages_written = {entry["page"] for entry in studies.load_registry().values()}
    on_disk = {f"docs/data/{f}" for f in os.listdir(os.path.join(ROOT, "docs", "data"))}
    assert on_disk - pages_written == set(), "pages no study regenerates"
    assert pages_written - on_disk == set(), "registered pages never written"


def write_registry(tmp_path, study):
    path = tmp_path / "studies.yaml"
    path.write_text(yaml.safe_dump({"studies": {"broken": study}}))
    return str(path)


GOOD = {"about": "x", "page": "docs/data/x.md", "table": "stress",
        "steps": [{"sweep": "configs/paper/trajectory.yaml"}]}


@pytest.mark.parametrize("change, message", [
    ({"pages": "docs/data/y.md"}, "studies.broken: unknown key 'pages'"),
    ({"table": "no_such_table"}, "no page function 'no_such_table'"),
    ({"steps": [{"sweep": "a.yaml", "run": "b.yaml"}]}, "expected exactly one of sweep, run, bench, command"),
    ({"steps": [{"sweep": "configs/paper/trajectory.yaml", "variant": {}}]}, "unknown key 'variant' for a sweep step"),
    ({"steps": [{"command": ["true"]}]}, "a command step needs a name"),
])
def test_a_bad_registry_is_refused_naming_the_study_and_key(tmp_path, change, message):
    with pytest.raises(studies.RegistryError, match=message.replace("(", r"\(").replace(")", r"\)")):
        studies.load_registry(write_registry(tmp_path, {**GOOD, **change}))


def test_a_config_pattern_that_matches_nothing_is_an_error():
    with pytest.raises(studies.RegistryError, match="no config matches 'configs/none/\\*.yaml'"):
        studies.Study("s", {**GOOD, "steps": [{"sweep": "configs/none/*.yaml"}]}, "/tmp")


def test_a_quick_look_runs_the_study_and_writes_its_page_outside_docs(tmp_path):
    binary = os.environ.get("INFOSCHED_BIN")
    if not binary:
        pytest.skip("INFOSCHED_BIN not set (ctest sets it)")
    page = os.path.join(ROOT, "docs", "data", "split_cost.md")
    before = open(page).read()
    out = tmp_path / "split_cost"
    done = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "study.py"), "run", "split_cost",
                           "--runs", "2", "--bin", os.path.dirname(binary), "--out", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert open(page).read() == before
    text = (out / "page.md").read_text()
    assert "Quick look: every step at 2 realisations" in text
    rows = [line for line in text.splitlines() if line.startswith("| scheduled |") or line.startswith("| nlopt |")]
    assert len(rows) == 2 and all(line.count(" s / ") == 3 for line in rows), text
    # Each variant ran with its own change: "no splitting" wrote its config so.
    config = (out / "scheduled" / "without" / "config.yaml").read_text()
    assert "nonlinearity_threshold: 0" in config


def test_an_unknown_study_is_named_with_the_ones_there_are():
    done = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "study.py"), "page", "nope"],
                          capture_output=True, text=True)
    assert done.returncode != 0 and "no study 'nope'" in done.stderr and "stress" in done.stderr


def test_the_page_functions_are_exactly_those_the_registry_can_name():
    named = {entry["table"] for entry in studies.load_registry().values()}
    public = {n for n in dir(pages) if callable(getattr(pages, n)) and not n.startswith("_")
              and getattr(getattr(pages, n), "__module__", "") == pages.__name__}
    assert public - named <= {"paired_comparison"}
