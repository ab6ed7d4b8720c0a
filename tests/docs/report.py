"""How the documentation checks report: every problem on its own line
(file:line: what), a count on stderr, and the exit status."""
import sys


def report(problems, summary):
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} {summary}", file=sys.stderr)
    return 1 if problems else 0
