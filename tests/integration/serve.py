#!/usr/bin/python3
"""`infosched serve` against the offline run, and what it does with bad input.

1. One realisation of `simulate --tracks` streamed through `serve` as the
   loop saw it (a decision at 0 and after every measurement) gives the
   offline run's decisions: each platform's sensor and velocity at every
   sample of platforms.csv, and its tracks at the end.
2. Bad lines each get an error reply with their line number; the loop
   goes on and decides as if they had not been sent.
3. A loop that stopped after half the stream and was restored from its
   journal replies to the second half as one that never stopped.
4. Measurements shuffled within the reorder window give the tracks of the
   ordered stream.
5. Over TCP, the bad lines get the error replies they get on standard
   input, and a client that sends half the stream, goes, and comes back with
   the rest gets the replies of the whole stream on standard input.
6. Killed (SIGKILL) at random points and restored from its journal each
   time, a loop's next 100 replies are those of one never killed.

usage: serve.py INFOSCHED CONFIG POLICY OUTDIR"""
import csv
import json
import os
import random
import signal
import socket
import subprocess
import sys


def run(args, stdin=None):
    done = subprocess.run(args, input=stdin, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {done.returncode}\n{done.stdout}{done.stderr}")
    return done.stdout


def serve(infosched, config, policy, lines, *extra):
    out = run([infosched, "serve", config, "--policy", policy, *extra], "\n".join(lines) + "\n")
    return [json.loads(r) for r in out.splitlines()]


def over_tcp(infosched, config, policy, parts):
    """The replies of one `serve --listen` to each part, sent by a client of
    its own one after the other; and serve's exit status."""
    server = subprocess.Popen([infosched, "serve", config, "--policy", policy, "--listen", "127.0.0.1:0",
                               "--clients", str(len(parts))], stderr=subprocess.PIPE, text=True)
    replies = []
    try:
        port = int(server.stderr.readline().rsplit(":", 1)[1])
        for part in parts:
            with socket.create_connection(("127.0.0.1", port), timeout=60) as client:
                client.sendall(("\n".join(part) + "\n").encode())
                client.shutdown(socket.SHUT_WR)
                received = b""
                while chunk := client.recv(65536):
                    received += chunk
            replies.append([json.loads(r) for r in received.decode().splitlines()])
        server.wait(timeout=60)
    finally:
        if server.poll() is None:
            server.kill()
    return replies, server.returncode


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def measurement_line(row):
    setting = [float(v) for v in row["setting"].split(";")] if row["setting"] else []
    value = [float(row["value_0"])] + ([float(row["value_1"])] if row["value_1"] else [])
    return json.dumps({"type": "measurement", "time_s": float(row["time_s"]), "platform": row["receiver"],
                       "sensor": row["sensor"], "setting": setting, "value": value})


def loop_stream(measurements):
    lines = [json.dumps({"type": "decide", "time_s": 0.0})]
    for row in measurements:
        lines.append(measurement_line(row))
        lines.append(json.dumps({"type": "decide", "time_s": float(row["time_s"])}))
    return lines


def without_latency(replies):
    return [{k: v for k, v in r.items() if k != "latency_us"} for r in replies]


def check(failures, ok, message):
    if not ok:
        failures.append(message)


def main():
    infosched, config, policy, out = sys.argv[1:5]
    offline = os.path.join(out, "offline")
    run([infosched, "simulate", config, "--policy", policy, "--runs", "1", "--tracks", "--no-plot", "--out", offline])
    measurements = [r for r in read_csv(os.path.join(offline, "measurements.csv")) if r["realisation"] == "0"]
    samples = [r for r in read_csv(os.path.join(offline, "platforms.csv")) if r["realisation"] == "0"]
    final_tracks = [r for r in read_csv(os.path.join(offline, "tracks.csv")) if r["realisation"] == "0"]
    end = max(float(r["time_s"]) for r in final_tracks)
    final_tracks = [r for r in final_tracks if float(r["time_s"]) == end]
    failures = []

    # 1. The offline run's decisions and tracks.
    stream = loop_stream(measurements) + [json.dumps({"type": "tracks", "time_s": end})]
    replies = serve(infosched, config, policy, stream)
    actions = [r for r in replies if r["type"] == "actions"]
    check(failures, len(actions) == len(measurements) + 1,
          f"{len(actions)} decisions for {len(measurements)} measurements (expected one more)")
    errors = [r for r in replies if r["type"] == "error"]
    check(failures, not errors, f"errors on a clean stream: {errors[:3]}")
    mismatches = 0
    for s in samples:
        t = float(s["time_s"])
        # The decision in force at t: the last one at or before it.
        before = [a for a in actions if a["time_s"] <= t]
        if not before:
            continue
        chosen = next(x for x in before[-1]["actions"] if x["platform"] == s["platform"])
        v = chosen["velocity"]
        if (abs(v[0] - float(s["vx_mps"])) > 1e-9 or abs(v[1] - float(s["vy_mps"])) > 1e-9
                or chosen["sensor"] != s["sensor"]):
            mismatches += 1
    check(failures, mismatches == 0, f"{mismatches} of {len(samples)} platform samples differ from the offline run")
    tracks = replies[-1]
    check(failures, tracks["type"] == "tracks" and len(tracks["tracks"]) == len(final_tracks),
          f"final tracks: {len(tracks.get('tracks', []))} against the offline run's {len(final_tracks)}")
    for row in final_tracks:
        mean = [float(row[k]) for k in ("x_m", "vx_mps", "y_m", "vy_mps")]
        near = [t for t in tracks.get("tracks", []) if max(abs(a - b) for a, b in zip(t["mean"], mean)) < 1e-6]
        check(failures, len(near) == 1, f"no served track at the offline track {row['track']}'s mean {mean}")
    print(f"{len(actions)} decisions and {len(final_tracks)} final tracks against the offline run: "
          f"{mismatches} differences")

    # 2. Bad lines: an error each, with its line number; the rest unchanged.
    first = measurements[0]
    t0 = float(first["time_s"])  # the time the loop has reached when they come
    bad = [
        "{not json",
        json.dumps({"type": "fly", "time_s": t0}),
        json.dumps({"type": "measurement", "time_s": t0, "platform": "nowhere", "sensor": first["sensor"],
                    "value": [0.0]}),
        json.dumps({"type": "measurement", "time_s": t0, "platform": first["receiver"], "sensor": "radar",
                    "value": [0.0]}),
        json.dumps({"type": "measurement", "time_s": t0, "platform": first["receiver"], "sensor": first["sensor"],
                    "value": [4.0]}),
        json.dumps({"type": "measurement", "time_s": t0, "platform": first["receiver"], "sensor": first["sensor"],
                    "value": ["nan"]}),
        json.dumps({"type": "decide"}),
    ]
    clean = loop_stream(measurements[:20])
    mixed = clean[:3] + bad + clean[3:]
    # A measurement earlier than a decision already taken.
    mixed.append(measurement_line(measurements[0]))
    replies_mixed = serve(infosched, config, policy, mixed)
    errors = [r for r in replies_mixed if r["type"] == "error"]
    expected_lines = list(range(4, 4 + len(bad))) + [len(mixed)]
    check(failures, [e["line"] for e in errors] == expected_lines,
          f"error replies on lines {[e['line'] for e in errors]}, expected {expected_lines}")
    for e in errors:
        print(f"  line {e['line']}: {e['message'][:110]}")
    check(failures, "earlier than" in errors[-1]["message"], f"late measurement: {errors[-1]['message']}")
    check(failures, "outside what sensor" in errors[4]["message"], f"value outside: {errors[4]['message']}")
    clean_replies = without_latency(serve(infosched, config, policy, clean))
    kept = without_latency([r for r in replies_mixed if r["type"] != "error"])
    for r in clean_replies:
        r["line"] = r["line"] + (len(bad) if r["line"] > 3 else 0)
    check(failures, kept == clean_replies, "the bad lines changed what the loop decided")

    # 3. Stopped after half the stream, restored from its journal.
    journal = os.path.join(out, "journal.jsonl")
    if os.path.exists(journal):
        os.remove(journal)
    whole = loop_stream(measurements)
    half = len(whole) // 2
    serve(infosched, config, policy, whole[:half], "--journal", journal)
    resumed = without_latency(serve(infosched, config, policy, whole[half:], "--journal", journal,
                                    "--restore", journal))
    never_stopped = without_latency(serve(infosched, config, policy, whole))[-len(resumed):]
    for r in never_stopped:
        r["line"] -= half
    check(failures, resumed == never_stopped, "the restored loop replies differently from one never stopped")
    with open(journal) as f:
        check(failures, len(f.read().splitlines()) == len(whole), "the journal does not hold every accepted line")

    # 4. Shuffled within the reorder window: the ordered stream's tracks.
    rows = measurements[:60]
    shuffled = sorted(rows, key=lambda r: float(r["time_s"]) + random.Random(int(float(r["time_s"]) * 1e6))
                      .uniform(0.0, 0.9))
    tail = [json.dumps({"type": "tracks", "time_s": float(rows[-1]["time_s"])})]
    ordered_tracks = serve(infosched, config, policy, [measurement_line(r) for r in rows] + tail)[-1]
    shuffled_tracks = serve(infosched, config, policy, [measurement_line(r) for r in shuffled] + tail,
                            "--reorder-window", "1")[-1]
    check(failures, shuffled != rows, "the shuffle left the stream in order")
    ordered_tracks["line"] = shuffled_tracks["line"]
    check(failures, ordered_tracks == shuffled_tracks, "a reordered stream gives other tracks")

    # 5. Over TCP: the bad lines, then a client that goes and comes back.
    (tcp_mixed,), status_mixed = over_tcp(infosched, config, policy, [mixed])
    tcp_errors = [r for r in tcp_mixed if r["type"] == "error"]
    check(failures, tcp_errors == errors and status_mixed == 0,
          "the bad lines over TCP got other replies than on standard input")
    parts, status = over_tcp(infosched, config, policy, [whole[:half], whole[half:]])
    over_tcp_replies = [without_latency(p) for p in parts]
    stdin_replies = without_latency(serve(infosched, config, policy, whole))
    first_half = [r for r in stdin_replies if r["line"] <= half]
    second_half = [dict(r, line=r["line"] - half) for r in stdin_replies if r["line"] > half]
    check(failures, over_tcp_replies == [first_half, second_half] and status == 0,
          f"over TCP: {len(parts[0])} + {len(parts[1])} replies, exit {status}; on standard input "
          f"{len(first_half)} + {len(second_half)}")

    # 6. kill -9 at random points, then restore: the next 100 replies.
    kills = random.Random(7).sample(range(10, len(whole) - 220), 4)
    for kill_at in kills:
        journal = os.path.join(out, f"killed_{kill_at}.jsonl")
        if os.path.exists(journal):
            os.remove(journal)
        victim = subprocess.Popen([infosched, "serve", config, "--policy", policy, "--journal", journal],
                                  stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        # Up to the kill point, each decide's reply read back: those lines are in.
        for line in whole[:kill_at]:
            victim.stdin.write(line + "\n")
            victim.stdin.flush()
            if '"decide"' in line:
                victim.stdout.readline()
        victim.send_signal(signal.SIGKILL)
        victim.wait()
        # What it had accepted is in its journal; the client sends on from there.
        with open(journal) as f:
            kept = len(f.read().splitlines())
        after = whole[kept:kept + 200]
        restored = without_latency(serve(infosched, config, policy, after, "--restore", journal))[:100]
        never = without_latency(serve(infosched, config, policy, whole[:kept + 200]))
        never = [dict(r, line=r["line"] - kept) for r in never if r["line"] > kept][:100]
        check(failures, kept >= kill_at - 1 and restored == never and len(restored) == 100,
              f"killed after line {kill_at} (journal {kept} lines): the restored loop replies differently")
    print(f"killed at lines {sorted(kills)} and restored: the next 100 replies as never killed")

    if failures:
        sys.exit("serve: " + "; ".join(failures))
    print("serve: the offline run's decisions and tracks, bad lines refused, journal restored, reorder window, "
          "a TCP client that comes back, kill -9 and restore")


if __name__ == "__main__":
    main()
