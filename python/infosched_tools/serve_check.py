"""Stream a simulated realisation through `infosched serve` over loopback TCP
and report, decision by decision, whether each action equals the one the run
took (they must, whenever no budget cuts a search short).

    infosched simulate CONFIG --policy P --stream --out OUT
    python3 -m infosched_tools.serve_check INFOSCHED CONFIG OUT/streams/r000000.jsonl --policy P

The stream's realisation (rNNNNNN in its name) keys serve's decisions as
that realisation of the run. Exit status 0 when every decision is the run's,
1 otherwise."""
import argparse
import json
import os
import re
import socket
import subprocess
import sys


def served(infosched, config, policy, realisation, lines):
    """The replies of `serve --listen` to `lines`, sent by one TCP client."""
    server = subprocess.Popen([infosched, "serve", config, "--policy", policy, "--realisation", str(realisation),
                               "--listen", "127.0.0.1:0", "--clients", "1"], stderr=subprocess.PIPE, text=True)
    try:
        banner = server.stderr.readline()
        match = re.search(r"listening on [0-9.]+:(\d+)", banner)
        if not match:
            server.kill()
            sys.exit(f"serve did not start: {banner}{server.stderr.read()}")
        with socket.create_connection(("127.0.0.1", int(match.group(1))), timeout=120) as client:
            client.sendall(("\n".join(lines) + "\n").encode())
            client.shutdown(socket.SHUT_WR)
            received = b""
            while chunk := client.recv(1 << 16):
                received += chunk
        server.wait(timeout=120)
    finally:
        if server.poll() is None:
            server.kill()
    return [json.loads(r) for r in received.decode().splitlines()]


def differences(expected, got):
    """What differs between the run's actions and serve's at one decision."""
    if got.get("type") != "actions":
        return [f"serve replied {got}"]
    out = []
    for want, have in zip(expected["actions"], got["actions"]):
        for key in ("sensor", "setting", "velocity"):
            if want[key] != have[key]:
                out.append(f"{want['platform']} {key} {have[key]} instead of {want[key]}")
    if expected["time_s"] != got["time_s"]:
        out.append(f"at {got['time_s']} s instead of {expected['time_s']} s")
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("infosched")
    parser.add_argument("config")
    parser.add_argument("stream", help="streams/rNNNNNN.jsonl of `simulate --stream` (its _actions file beside it)")
    parser.add_argument("--policy", required=True, help="the policy the run flew")
    args = parser.parse_args(argv)
    match = re.search(r"r(\d+)\.jsonl$", args.stream)
    if not match:
        sys.exit(f"{args.stream}: expected a file named rNNNNNN.jsonl")
    with open(args.stream) as f:
        lines = [line.rstrip("\n") for line in f if line.strip()]
    with open(args.stream[: -len(".jsonl")] + "_actions.jsonl") as f:
        expected = [json.loads(line) for line in f if line.strip()]
    replies = [r for r in served(args.infosched, args.config, args.policy, int(match.group(1)), lines)
               if r.get("type") in ("actions", "error")]
    differ = 0
    for k, want in enumerate(expected):
        got = replies[k] if k < len(replies) else {"type": "none"}
        found = differences(want, got)
        if found:
            differ += 1
            print(f"decision {k} at {want['time_s']:.6f} s: " + "; ".join(found))
    if len(replies) != len(expected):
        print(f"serve replied to {len(replies)} decisions, the run took {len(expected)}")
        differ += 1
    latencies = sorted(r["latency_us"] for r in replies if r.get("type") == "actions")
    median = latencies[len(latencies) // 2] if latencies else float("nan")
    print(f"{os.path.basename(args.stream)}: {len(expected)} decisions, {len(expected) - differ} as the run took them "
          f"(median latency {median:.0f} us)")
    return 0 if differ == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
