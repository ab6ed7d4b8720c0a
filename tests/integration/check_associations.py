#!/usr/bin/python3
"""associations.csv of `infosched track --associations` against the
measurement log it replayed: one row per measurement, in the log's order,
with the log's receiver, sensor and origin; and, for a log without false
alarms, every measurement either taken by a track or starting one in the
most probable hypothesis, the tracks named being ones the tracker reported.

    check_associations.py MEASUREMENTS_CSV REPLAY_DIR
"""
import csv
import sys


def main(measurements_path, replay):
    log = list(csv.DictReader(open(measurements_path)))
    rows = list(csv.DictReader(open(f"{replay}/associations.csv")))
    assert len(rows) == len(log), f"{len(rows)} association rows for {len(log)} measurements"
    reported = {(r["realisation"], r["track"]) for r in csv.DictReader(open(f"{replay}/tracks.csv"))}
    named = set()
    for i, (m, a) in enumerate(zip(log, rows)):
        for key in ("realisation", "receiver", "sensor"):
            assert m[key] == a[key], f"row {i + 2}: {key} {a[key]!r}, the log has {m[key]!r}"
        assert float(m["time_s"]) == float(a["time_s"]), f"row {i + 2}: time {a['time_s']} against {m['time_s']}"
        origin = "" if m["origin"] == "clutter" else m["origin"]
        assert a["origin"] == origin, f"row {i + 2}: origin {a['origin']!r}, the log has {m['origin']!r}"
        assert a["track"] == "" or a["started"] == "", f"row {i + 2}: both a track and a start"
        assert origin, "this check is for a log without false alarms"
        assert a["track"] or a["started"], f"row {i + 2}: a target's measurement neither taken nor starting a track"
        assert 0.0 < float(a["hypothesis_probability"]) <= 1.0 and int(a["hypotheses"]) >= 1
        if a["track"]:
            named.add((a["realisation"], a["track"]))
    missing = named - reported
    assert not missing, f"tracks named but never reported: {sorted(missing)[:5]}"
    print(f"{len(rows)} associations: {sum(1 for a in rows if a['track'])} taken by a track, "
          f"{sum(1 for a in rows if a['started'])} starting one")


if __name__ == "__main__":
    main(*sys.argv[1:])
