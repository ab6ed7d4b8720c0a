#!/usr/bin/python3
"""Share of realisations in which any track was reported, from a clutter-only
run's runs.csv (no target is present, so GOSPA is positive exactly when a
false track was reported in some bin).

    check_false_tracks.py DIR MAX_SHARE
"""
import csv
import sys


def main(argv):
    with open(f"{argv[1]}/runs.csv") as f:
        rows = list(csv.DictReader(f))
    with_false = sum(1 for r in rows if float(r["gospa_m"]) > 0.0)
    share = with_false / len(rows)
    ok = share <= float(argv[2])
    print(f"{'ok  ' if ok else 'FAIL'} {with_false} of {len(rows)} realisations reported a track "
          f"(share {share:.4f}, want <= {argv[2]})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
