"""The weaving trajectory against its definition: constant speed, the heading
swinging by the given amount, and positions that integrate the velocity."""
import math

import pytest

from infosched_tools.weaving_path import weaving_path


def test_the_path_keeps_its_speed_and_swings_its_heading_by_the_amount_given():
    rows = weaving_path(0.0, 0.0, 25.0, 10.0, 40.0, 60.0, 120.0, 0.5)
    assert rows[0][:3] == (0.0, 0.0, 0.0) and rows[-1][0] == 120.0
    headings = [math.degrees(math.atan2(vy, vx)) for _, _, _, vx, vy in rows]
    for _, _, _, vx, vy in rows:
        assert math.hypot(vx, vy) == pytest.approx(25.0, rel=1e-12)
    # The swing's extremes at a quarter and three quarters of the period.
    assert max(headings) == pytest.approx(50.0, abs=1e-9)
    assert min(headings) == pytest.approx(-30.0, abs=1e-9)


def test_positions_integrate_the_velocity():
    rows = weaving_path(100.0, -50.0, 20.0, 0.0, 40.0, 60.0, 60.0, 0.5)
    for (t0, x0, y0, vx0, vy0), (t1, x1, y1, vx1, vy1) in zip(rows, rows[1:]):
        # A step's displacement is its mid-point velocity times the step:
        # within the heading's curvature of the mean of its end velocities.
        dt = t1 - t0
        assert abs((x1 - x0) / dt - (vx0 + vx1) / 2) < 0.05
        assert abs((y1 - y0) / dt - (vy0 + vy1) / 2) < 0.05
    # Over a whole period the mean heading is the path's: it ends due east.
    assert abs(rows[-1][2] - rows[0][2]) < 1.0
