#!/usr/bin/python3
"""The plugin SDK list (framework/sdk_headers.txt) is closed under #include:
every header it lists exists and includes, of the framework's headers, only
listed ones. (The build enforces the other half: plugins compile against the
SDK headers alone.)

    sdk_headers.py FRAMEWORK_INCLUDE_DIR SDK_LIST
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"(infosched/[^"]+)"', re.MULTILINE)


def main(argv):
    root, listing = argv[1], argv[2]
    with open(listing) as f:
        sdk = [line.strip() for line in f if line.strip() and not line.startswith("#")]
    problems = []
    if len(set(sdk)) != len(sdk):
        problems.append("a header is listed twice")
    listed = set(sdk)
    for header in sdk:
        path = os.path.join(root, header)
        if not os.path.isfile(path):
            problems.append(f"{header}: listed but does not exist")
            continue
        with open(path) as f:
            for included in INCLUDE.findall(f.read()):
                if included not in listed:
                    problems.append(f"{header} includes {included}, which is not in the SDK: "
                                    "add it to the list or include it only from a source file")
    for p in problems:
        print("FAIL:", p)
    if not problems:
        print(f"the SDK's {len(sdk)} headers are closed under #include")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
