"""Writes a weaving target's trajectory file (time_s, x_m, y_m, vx_mps,
vy_mps) for a config's `trajectory_file`: constant speed, the heading
swinging sinusoidally about a mean heading.

    python3 -m infosched_tools.weaving_path OUT.csv X0 Y0 SPEED_MPS HEADING_DEG SWING_DEG PERIOD_S DURATION_S [STEP_S]
"""
import math
import sys


def weaving_path(x0, y0, speed, heading_deg, swing_deg, period_s, duration_s, step_s=0.5):
    """Rows (t, x, y, vx, vy): heading(t) = heading + swing sin(2 pi t / period),
    integrated exactly over each step's mid-point heading."""
    rows, x, y = [], x0, y0
    steps = int(round(duration_s / step_s))
    for k in range(steps + 1):
        t = k * step_s
        h = math.radians(heading_deg + swing_deg * math.sin(2 * math.pi * t / period_s))
        rows.append((t, x, y, speed * math.cos(h), speed * math.sin(h)))
        mid = math.radians(heading_deg + swing_deg * math.sin(2 * math.pi * (t + step_s / 2) / period_s))
        x += speed * math.cos(mid) * step_s
        y += speed * math.sin(mid) * step_s
    return rows


def main(argv):
    out, *numbers = argv
    rows = weaving_path(*[float(v) for v in numbers])
    with open(out, "w") as f:
        f.write("time_s,x_m,y_m,vx_mps,vy_mps\n")
        for r in rows:
            f.write(",".join(f"{v:.6g}" if i == 0 else f"{v:.3f}" for i, v in enumerate(r)) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
