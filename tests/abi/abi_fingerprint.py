#!/usr/bin/python3
"""The plugin ABI must change its number whenever what crosses the plugin
boundary changes. Hashes every public header a plugin can reach from the
plugin-facing entry headers and the SDK list (following #include "infosched/..."), with
comments and whitespace removed, and compares it with the hash recorded for
the current INFOSCHED_PLUGIN_ABI_VERSION in tests/abi/fingerprint.txt.

    abi_fingerprint.py INCLUDE_DIR FINGERPRINT_FILE [--update]

A changed hash under an unchanged ABI number fails: bump
INFOSCHED_PLUGIN_ABI_VERSION (plugin/abi.hpp), then run with --update to
record the new hash under the new number. A comment-only edit changes nothing.
"""
import hashlib
import os
import re
import sys

ENTRY = ["infosched/plugin/manifest.hpp", "infosched/sensing/sensor_model.hpp", "infosched/reward/reward.hpp",
         "infosched/reward/closed_form.hpp",
         "infosched/search/action_search.hpp", "infosched/conformance/gtest/conformance_suites.hpp",
         "infosched/conformance/load_plugin.hpp", "infosched/search/decision_context.hpp",
         "infosched/planning/horizon_objective.hpp"]


def normalised(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    return " ".join(text.split())


def sdk_headers(include_dir):
    """Every header of the SDK list next to the include directory
    (framework/sdk_headers.txt): a plugin may include any of them."""
    listed = os.path.join(include_dir, os.pardir, "sdk_headers.txt")
    if not os.path.exists(listed):
        return []
    return [line.strip() for line in open(listed) if line.strip() and not line.startswith("#")]


def reachable(include_dir):
    seen, todo = set(), list(ENTRY) + sdk_headers(include_dir)
    while todo:
        header = todo.pop()
        if header in seen:
            continue
        seen.add(header)
        with open(os.path.join(include_dir, header)) as f:
            for inc in re.findall(r'#include\s+"(infosched/[^"]+)"', f.read()):
                todo.append(inc)
    return sorted(seen)


def main(include_dir, fingerprint_file, *flags):
    h = hashlib.sha256()
    headers = reachable(include_dir)
    for header in headers:
        with open(os.path.join(include_dir, header)) as f:
            h.update(header.encode() + b"\0" + normalised(f.read()).encode() + b"\0")
    digest = h.hexdigest()
    with open(os.path.join(include_dir, "infosched/plugin/abi.hpp")) as f:
        version = int(re.search(r"#define INFOSCHED_PLUGIN_ABI_VERSION (\d+)", f.read()).group(1))
    recorded = {}
    if os.path.exists(fingerprint_file):
        for line in open(fingerprint_file):
            if line.strip() and not line.startswith("#"):
                v, d = line.split()
                recorded[int(v)] = d
    if "--update" in flags:
        recorded[version] = digest
        with open(fingerprint_file, "w") as f:
            f.write("# ABI version and the hash of the plugin-facing headers (tests/abi/abi_fingerprint.py)\n")
            for v in sorted(recorded):
                f.write(f"{v} {recorded[v]}\n")
        print(f"recorded ABI {version}: {digest} over {len(headers)} headers")
        return 0
    if recorded.get(version) == digest:
        print(f"ABI {version}: the {len(headers)} plugin-facing headers are as recorded")
        return 0
    if version in recorded:
        print(f"FAILED: the plugin-facing headers changed but INFOSCHED_PLUGIN_ABI_VERSION is still {version}. "
              "Plugins built against the old headers would load and misbehave: bump the ABI version in "
              "plugin/abi.hpp, then record it with tests/abi/abi_fingerprint.py INCLUDE_DIR FILE --update")
    else:
        print(f"FAILED: no fingerprint recorded for ABI {version}; record it with --update")
    print("headers:", ", ".join(headers))
    return 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
