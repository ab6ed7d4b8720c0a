"""What `infosched serve` costs while a stream is replayed into it over
loopback TCP: each decision's latency as serve measures it (latency_us) and
as the client sees it (from sending `decide` to reading its reply), the
input it takes per second, and its resident memory as the stream goes.

    python3 -m infosched_tools.serve_latency INFOSCHED CONFIG POLICY STREAM --speed 10 --out RESULT.json
    python3 -m infosched_tools.serve_latency INFOSCHED CONFIG POLICY STREAM --soak 1000000 --out RESULT.json

--speed S replays the stream S times faster than its own clock (0: as fast
as it goes); --soak N repeats it, shifted in time and without positions, until
N measurements have gone in, and stops by itself."""
import argparse
import json
import re
import socket
import subprocess
import sys
import threading
import time


def resident_mb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def percentile(values, q):
    if not values:
        return float("nan")
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def soaked(lines, measurements):
    """The stream repeated, each copy shifted past the last, until it holds
    `measurements` measurements; positions left out (serve has its own)."""
    messages = [json.loads(line) for line in lines]
    span = max(m["time_s"] for m in messages) + 1.0
    count, k = 0, 0
    while count < measurements:
        for m in messages:
            m = dict(m, time_s=m["time_s"] + k * span)
            m.pop("position", None)
            if m["type"] == "measurement":
                if count == measurements:
                    return
                count += 1
            yield json.dumps(m)
        k += 1


def replay(infosched, config, policy, lines, speed):
    server = subprocess.Popen([infosched, "serve", config, "--policy", policy, "--listen", "127.0.0.1:0",
                               "--clients", "1"], stderr=subprocess.PIPE, text=True)
    banner = server.stderr.readline()
    match = re.search(r"listening on [0-9.]+:(\d+)", banner)
    if not match:
        server.kill()
        sys.exit(f"serve did not start: {banner}")
    memory = [(0, resident_mb(server.pid))]
    sent_at = {}  # line number of a decide -> when it was sent
    round_trips, latencies = [], []
    sent = [0]
    client = socket.create_connection(("127.0.0.1", int(match.group(1))), timeout=600)
    client.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

    def send():
        start = time.monotonic()
        t0 = None
        buffer = []
        for n, line in enumerate(lines, start=1):
            message_time = json.loads(line)["time_s"] if speed > 0 or '"decide"' in line else None
            if speed > 0:
                t0 = message_time if t0 is None else t0
                wait = start + (message_time - t0) / speed - time.monotonic()
                if wait > 0:
                    if buffer:
                        client.sendall("".join(buffer).encode())
                        buffer = []
                    time.sleep(wait)
            if '"decide"' in line:
                if buffer:
                    client.sendall("".join(buffer).encode())
                    buffer = []
                sent_at[n] = time.monotonic()
                client.sendall((line + "\n").encode())
            else:
                buffer.append(line + "\n")
                if len(buffer) >= 256:
                    client.sendall("".join(buffer).encode())
                    buffer = []
            sent[0] = n
            if n % 20000 == 0:
                memory.append((n, resident_mb(server.pid)))
        if buffer:
            client.sendall("".join(buffer).encode())
        memory.append((sent[0], resident_mb(server.pid)))
        client.shutdown(socket.SHUT_WR)

    started = time.monotonic()
    sender = threading.Thread(target=send)
    sender.start()
    pending = b""
    errors = 0
    while chunk := client.recv(1 << 16):
        pending += chunk
        *complete, pending = pending.split(b"\n")
        now = time.monotonic()
        for raw in complete:
            reply = json.loads(raw)
            if reply["type"] == "actions":
                latencies.append(reply["latency_us"])
                round_trips.append((now - sent_at.pop(reply["line"])) * 1e6)
            elif reply["type"] == "error":
                errors += 1
    sender.join()
    wall = time.monotonic() - started
    client.close()
    server.wait(timeout=600)
    return {"lines": sent[0], "decisions": len(latencies), "errors": errors, "wall_s": wall,
            "lines_per_s": sent[0] / wall,
            "latency_us": {"median": percentile(latencies, 0.5), "p99": percentile(latencies, 0.99),
                           "max": max(latencies) if latencies else float("nan")},
            "round_trip_us": {"median": percentile(round_trips, 0.5), "p99": percentile(round_trips, 0.99)},
            "resident_mb": memory}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("infosched")
    parser.add_argument("config")
    parser.add_argument("policy")
    parser.add_argument("stream")
    parser.add_argument("--speed", type=float, default=0.0, help="times its own clock (0: as fast as it goes)")
    parser.add_argument("--soak", type=int, default=0, help="repeat the stream until this many measurements")
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    with open(args.stream) as f:
        lines = [line.rstrip("\n") for line in f if line.strip()]
    if args.soak:
        lines = list(soaked(lines, args.soak))
    result = replay(args.infosched, args.config, args.policy, lines, args.speed if not args.soak else 0.0)
    result.update({"config": args.config, "policy": args.policy, "speed": args.speed, "soak": args.soak})
    with open(args.out, "w") as f:
        json.dump(result, f, indent=1)
    print(f"{args.config} {args.policy} speed {args.speed or 'max'}{' soak' if args.soak else ''}: "
          f"{result['decisions']} decisions, latency median {result['latency_us']['median']:.0f} us, "
          f"p99 {result['latency_us']['p99']:.0f} us; round trip median {result['round_trip_us']['median']:.0f} us; "
          f"{result['lines_per_s']:.0f} lines/s; resident {result['resident_mb'][0][1]:.1f} -> "
          f"{result['resident_mb'][-1][1]:.1f} MB; errors {result['errors']}")


if __name__ == "__main__":
    main()
