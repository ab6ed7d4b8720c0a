"""The study registry (scripts/studies.yaml) and its driver: each study's
steps run through `infosched sweep`, `infosched run`, the benchmarks or a
command, into results/studies/NAME, and its page of docs/data is written
from their outputs (pages.py), atomically.

    scripts/study.py list
    scripts/study.py run NAME [NAME ...] [--runs N] [--bin DIR] [--out DIR] [--page-to PATH]
    scripts/study.py page NAME [--out DIR] [--page-to PATH]

--runs N overrides every step's realisations: a quick look, whose page says
so and goes to the study's results folder (or --page-to), never to docs/data. --bin is the folder of the
infosched and infosched_bench to use (default: the build tree's, built
first).
"""
import argparse
import glob
import json
import os
import shutil
import subprocess
import sys
import time

import yaml

from . import pages
from .tables import sweep_points

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
REGISTRY = os.path.join(ROOT, "scripts", "studies.yaml")
STEP_KINDS = ("sweep", "run", "bench", "command")
STEP_KEYS = {"sweep": {"name", "variants", "set", "policies", "runs", "seed", "threads", "plot", "keep_records"},
             "run": {"name", "set", "policies", "runs", "seed", "threads"},
             "bench": {"name", "repetitions"},
             "command": {"name"}}
STUDY_KEYS = {"about", "page", "steps", "table", "images", "runs"}


class RegistryError(Exception):
    pass


class Step:
    """One step of a study, resolved: its kind, its output path, its settings."""

    def __init__(self, kind, name, target, settings, out):
        self.kind, self.name, self.target, self.settings = kind, name, target, settings
        self.path = os.path.join(out, name)

    def points(self):
        """A sweep's point folders in order: [(folder, variant)]."""
        # sweep.csv numbers the points of a sweep without variants, whose
        # folders are point_NN.
        def folder(point):
            return f"point_{int(point):02d}" if point.isdigit() else point
        return [(os.path.join(self.path, folder(p)), v) for p, v in sweep_points(self.path)]

    def output(self):
        """A command's standard output."""
        with open(self.path + ".txt") as f:
            return f.read()

    def wall_s(self):
        with open(self.path + ".wall") as f:
            return float(f.read())


class Study:
    def __init__(self, name, entry, out, runs_override=None):
        self.name, self.entry = name, entry
        self.out = out
        self.runs_override = runs_override
        self.runs = runs_override or entry.get("runs")
        self.steps = resolve_steps(name, entry, out)

    def step(self, name):
        return next(s for s in self.steps if s.name == name)

    def sweeps(self):
        return [s for s in self.steps if s.kind == "sweep"]


def load_registry(path=REGISTRY):
    with open(path) as f:
        registry = yaml.safe_load(f)
    studies = registry.get("studies") if isinstance(registry, dict) else None
    if not isinstance(studies, dict) or not studies:
        raise RegistryError(f"{path}: expected a mapping 'studies' of study names")
    for name, entry in studies.items():
        check_study(path, name, entry)
    return studies


def check_study(path, name, entry):
    where = f"{path}: studies.{name}"
    if not isinstance(entry, dict):
        raise RegistryError(f"{where}: expected a mapping with {', '.join(sorted(STUDY_KEYS))}")
    unknown = set(entry) - STUDY_KEYS
    if unknown:
        raise RegistryError(f"{where}: unknown key '{sorted(unknown)[0]}'; allowed: {', '.join(sorted(STUDY_KEYS))}")
    for key in ("about", "page", "steps", "table"):
        if key not in entry:
            raise RegistryError(f"{where}: '{key}' is missing")
    if not hasattr(pages, entry["table"]) or entry["table"].startswith("_"):
        raise RegistryError(f"{where}.table: no page function '{entry['table']}' in infosched_tools/pages.py")
    for i, step in enumerate(entry["steps"]):
        kinds = [k for k in STEP_KINDS if k in step]
        if len(kinds) != 1:
            raise RegistryError(f"{where}.steps[{i}]: expected exactly one of {', '.join(STEP_KINDS)}")
        unknown = set(step) - {kinds[0]} - STEP_KEYS[kinds[0]]
        if unknown:
            raise RegistryError(f"{where}.steps[{i}]: unknown key '{sorted(unknown)[0]}' for a {kinds[0]} step; "
                                f"allowed: {', '.join(sorted(STEP_KEYS[kinds[0]]))}")
        if kinds[0] == "command" and "name" not in step:
            raise RegistryError(f"{where}.steps[{i}]: a command step needs a name")


def configs_of(target):
    """A step's configs: a path or a list of paths and globs, in order."""
    configs = []
    for pattern in [target] if isinstance(target, str) else target:
        found = sorted(glob.glob(os.path.join(ROOT, pattern)))
        if not found:
            raise RegistryError(f"{REGISTRY}: no config matches '{pattern}'")
        configs += [os.path.relpath(f, ROOT) for f in found]
    return configs


def resolve_steps(study_name, entry, out):
    steps = []
    for step in entry["steps"]:
        kind = next(k for k in STEP_KINDS if k in step)
        settings = {k: v for k, v in step.items() if k != kind}
        if kind in ("sweep", "run"):
            configs = configs_of(step[kind])
            if "name" in step and len(configs) > 1:
                raise RegistryError(f"{REGISTRY}: studies.{study_name}: a named step runs one config")
            for config in configs:
                name = step.get("name", os.path.splitext(os.path.basename(config))[0])
                steps.append(Step(kind, name, config, settings, out))
        elif kind == "bench":
            steps.append(Step(kind, step.get("name", "bench"), step[kind], settings, out))
        else:
            steps.append(Step(kind, step["name"], step[kind], settings, out))
    names = [s.name for s in steps]
    for n in names:
        if names.count(n) > 1:
            raise RegistryError(f"{REGISTRY}: studies.{study_name}: two steps write '{n}'")
    return steps


def yaml_value(v):
    """A registry value as the YAML text `--set` and `--variant` take."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, dict)):
        return yaml.safe_dump(v, default_flow_style=True).strip()
    return str(v)


def own_build(bin_dir):
    """The environment in which the binaries of `bin_dir` load their own
    build's core library, so that a copied build runs its own."""
    env = dict(os.environ)
    lib = os.path.join(bin_dir, "..", "lib")
    env["LD_LIBRARY_PATH"] = lib + (":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
    return env


def environment(bin_dir):
    env = own_build(bin_dir)
    python = os.path.join(ROOT, "python")
    module = os.path.join(bin_dir, "..", "python")
    env["PYTHONPATH"] = os.pathsep.join(p for p in (python, module, env.get("PYTHONPATH")) if p)
    return env


def run_step(step, study, bin_dir, env):
    infosched = os.path.join(bin_dir, "infosched")
    s = step.settings
    runs = study.runs_override or s.get("runs")
    common = []
    if runs:
        common += ["--runs", str(runs)]
    for key in ("seed", "threads"):
        if key in s:
            common += [f"--{key}", str(s[key])]
    for p in s.get("policies", []):
        common += ["--policy", p]
    if step.kind == "sweep":
        # A sweep of values alone has its points; otherwise at least the config as it is.
        variants = s.get("variants") or ({} if s.get("set") else {"as_is": {}})
        command = [infosched, "sweep", step.target, "--out", step.path] + common
        for name, changes in variants.items():
            command += ["--variant", f"{name}:" + ";".join(f"{k}={yaml_value(v)}" for k, v in (changes or {}).items())]
        for key, values in (s.get("set") or {}).items():
            command += ["--set", f"{key}=" + ",".join(yaml_value(v) for v in values)]
        if not s.get("plot"):
            command.append("--no-plot")
        shutil.rmtree(step.path, ignore_errors=True)
        call(command, env, quiet=True)
        if s.get("keep_records", True) is False:
            for point, _ in step.points():
                shutil.rmtree(os.path.join(point, "records"), ignore_errors=True)
    elif step.kind == "run":
        command = [infosched, "run", step.target, "--out", step.path] + common
        for key, value in (s.get("set") or {}).items():
            command += ["--set", f"{key}={yaml_value(value)}"]
        shutil.rmtree(step.path, ignore_errors=True)
        call(command, env, quiet=False)
    elif step.kind == "bench":
        command = [os.path.join(bin_dir, "infosched_bench"), f"--benchmark_filter={step.target}",
                   f"--benchmark_repetitions={s.get('repetitions', 5)}", "--benchmark_report_aggregates_only=true",
                   f"--benchmark_out={step.path}.json", "--benchmark_out_format=json"]
        call(command, env, quiet=True)
    else:
        fill = {"bin": infosched, "bench": os.path.join(bin_dir, "infosched_bench"), "python": sys.executable,
                "out": study.out, "runs": str(study.runs or "")}
        command = [a.format(**fill) for a in step.target]
        start = time.monotonic()
        output = call(command, env, quiet=True, capture=True)
        with open(step.path + ".wall", "w") as f:
            f.write(f"{time.monotonic() - start:.3f}\n")
        with open(step.path + ".txt", "w") as f:
            f.write(output)


def call(command, env, quiet, capture=False):
    shown = " ".join(command)
    print(f"  $ {shown}", flush=True)
    done = subprocess.run(command, cwd=ROOT, env=env, text=True,
                          stdout=subprocess.PIPE if quiet or capture else None,
                          stderr=subprocess.PIPE if quiet or capture else None)
    if done.returncode != 0:
        sys.exit(f"study step failed (exit {done.returncode}): {shown}\n{(done.stderr or '')[-3000:]}")
    return done.stdout or ""


def write_page(study, page_to=None):
    text = getattr(pages, study.entry["table"])(study)
    note = (f"\n_Quick look: every step at {study.runs_override} realisations; not the registered study._\n"
            if study.runs_override else "")
    # A quick look never replaces the registered page.
    default = os.path.join(study.out, "page" + os.path.splitext(study.entry["page"])[1]) if study.runs_override \
        else os.path.join(ROOT, study.entry["page"])
    path = page_to or default
    said = f"Written by `scripts/study.py run {study.name}` (scripts/studies.yaml)."
    header = f"<!-- {said} -->\n" if path.endswith(".md") else f"# {said}\n"
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path + ".partial", "w") as f:
        f.write(header + text.rstrip("\n") + "\n" + note)
    os.replace(path + ".partial", path)
    if path == os.path.join(ROOT, study.entry["page"]):
        for source, target in (study.entry.get("images") or {}).items():
            os.makedirs(os.path.join(ROOT, "docs", "img"), exist_ok=True)
            shutil.copyfile(os.path.join(study.out, source), os.path.join(ROOT, "docs", "img", target))
    return path


def build(bin_dir):
    if bin_dir is None:
        call(["cmake", "--preset", "default"], os.environ, quiet=True)
        call(["cmake", "--build", "--preset", "default", "-j2"], os.environ, quiet=True)
        return os.path.join(ROOT, "build", "default", "bin")
    return os.path.abspath(bin_dir)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="scripts/study.py", description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="action", required=True)
    sub.add_parser("list", help="the registered studies, their pages and what they run")
    for action in ("run", "page"):
        p = sub.add_parser(action, help="run studies and write their pages" if action == "run"
                           else "rewrite a study's page from its results")
        p.add_argument("names", nargs="+", metavar="NAME", help="a registered study, or all")
        p.add_argument("--out", help="results folder (default results/studies/NAME)")
        p.add_argument("--page-to", help="write the page here instead of its place in docs/data")
        if action == "run":
            p.add_argument("--runs", type=int, help="realisations of every step (a quick look)")
            p.add_argument("--bin", help="folder of infosched and infosched_bench (default: build the tree's)")
    args = parser.parse_args(argv)
    try:
        studies = load_registry()
    except RegistryError as e:
        sys.exit(f"study: {e}")
    if args.action == "list":
        for name, entry in studies.items():
            print(f"{name:<30} {entry['page']}\n{'':<30} {entry['about']}")
        return 0
    names = list(studies) if args.names == ["all"] else args.names
    for name in names:
        if name not in studies:
            sys.exit(f"study: no study '{name}' in {os.path.relpath(REGISTRY, ROOT)}; it has: {', '.join(studies)}")
    if len(names) > 1 and (args.out or args.page_to):
        sys.exit("study: --out and --page-to name one study's folder and page; give one study")
    bin_dir = build(args.bin) if args.action == "run" else None
    env = environment(bin_dir) if bin_dir else None
    for name in names:
        out = os.path.abspath(args.out or os.path.join(ROOT, "results", "studies", name))
        runs = getattr(args, "runs", None)
        marker = os.path.join(out, "study.json")
        if args.action == "page" and os.path.exists(marker):
            with open(marker) as f:
                runs = json.load(f).get("runs")
        try:
            study = Study(name, studies[name], out, runs)
        except RegistryError as e:
            sys.exit(f"study: {e}")
        if args.action == "run":
            print(f"== {name}: {studies[name]['about']}", flush=True)
            os.makedirs(out, exist_ok=True)
            with open(marker, "w") as f:
                json.dump({"runs": runs}, f)
            for step in study.steps:
                run_step(step, study, bin_dir, env)
        written = write_page(study, args.page_to)
        shown = os.path.relpath(written, ROOT) if written.startswith(ROOT + os.sep) else written
        print(f"{name}: page written to {shown}")
    return 0
