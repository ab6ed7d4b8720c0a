"""Which measurements one track took, from `infosched track --associations`:
a table of receiver x origin counts over a time window, then the list; or,
with origin=TARGET, what became of that target's measurements by receiver
(taken by an existing track, starting a track, or taken for a false alarm).
To look at one realisation of a simulated run:

    infosched simulate CONFIG --policy P --runs K --tracks --no-plot --out OUT
    (keep realisation K-1's rows of OUT/measurements.csv in LOG)
    infosched track CONFIG --measurements LOG --associations --out REPLAY
    python3 -m infosched_tools.associations REPLAY K-1 TRACK [FROM_S TO_S]
    python3 -m infosched_tools.associations REPLAY K-1 origin=TARGET [FROM_S TO_S]
"""
import collections
import csv
import math
import sys


def fates(rows, target, realisation, from_s, to_s):
    own = [r for r in rows if r["origin"] == target]
    fate = lambda r: "taken by a track" if r["track"] else "started a track" if r["started"] else "false alarm"
    counts = collections.Counter((r["receiver"], fate(r)) for r in own)
    print(f"{target}'s {len(own)} measurements, realisation {realisation}, {from_s:g}-{to_s:g} s: "
          + ", ".join(f"{n} {f}" for f, n in sorted(collections.Counter(fate(r) for r in own).items())))
    print("| receiver | in the most probable hypothesis | measurements |")
    print("|---|---|---|")
    for (receiver, f), n in sorted(counts.items()):
        print(f"| {receiver} | {f} | {n} |")


def main(replay, realisation, track, from_s=-math.inf, to_s=math.inf):
    from_s, to_s = float(from_s), float(to_s)
    rows = [r for r in csv.DictReader(open(f"{replay}/associations.csv"))
            if r["realisation"] == realisation and from_s <= float(r["time_s"]) <= to_s]
    if track.startswith("origin="):
        fates(rows, track.removeprefix("origin="), realisation, from_s, to_s)
        return
    taken = [r for r in rows if r["track"] == track or r["started"] == track]
    counts = collections.Counter((r["receiver"], r["origin"] or "false alarm") for r in taken)
    print(f"track {track}, realisation {realisation}, {from_s:g}-{to_s:g} s: took {len(taken)} of "
          f"{len(rows)} measurements")
    print("| receiver | origin | measurements |")
    print("|---|---|---|")
    for (receiver, origin), n in sorted(counts.items()):
        print(f"| {receiver} | {origin} | {n} |")
    print()
    for r in taken:
        how = "started by" if r["started"] == track else "took"
        print(f"{float(r['time_s']):8.2f} s  {how} {r['receiver']} {r['sensor']} ({r['origin'] or 'false alarm'})")


if __name__ == "__main__":
    main(*sys.argv[1:])
