"""One bearing update of one Gaussian component whose receiver is close: the
tracker's unscented update against the best a single Gaussian can do (the
exact posterior's mean and covariance), over the joint distribution of the
truth (drawn from the prior) and the bearing (drawn given the truth).

    python3 -m infosched_tools.close_range_update [--sigma-deg S] [TRIALS [DISTANCE_M...]]

Position only (the bearing depends on position alone): prior N(m, 4.4^2 I)
with m at a distance d from the receiver at the origin, bearing noise 1 deg
(or S), as paper B's tracks within 10 m of a receiver. The unscented update uses the
tracker's sigma points (alpha 1, beta 0, kappa 1 over the 4-D state, whose
velocity points sit at the mean's position: weight 0.6 at the mean, 0.1 at
+-sqrt(5) sigma along each axis). The exact moments integrate the posterior
along the rays from the receiver: the bearing fixes the ray up to its noise,
and the prior restricted to a ray, times the polar Jacobian r, is integrated
on a grid in r. Prints, per distance (default 3, 5, 10, 25 and 100 m; in
prior standard deviations as well, the tracker's ray_update.receiver_within_std
scale), the mean NEES (2 for a consistent update), the mean squared error
and the mean trace of the covariance.
"""
import sys

import numpy as np

SIGMA_BEARING = np.deg2rad(1.0)
SIGMA_POSITION = 4.4
DISTANCES = (3, 5, 10, 25, 100)


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def unscented_update(m, p, z):
    chol = np.linalg.cholesky(p)
    points = [m] + [m + s * np.sqrt(5) * chol[:, i] for s in (1, -1) for i in range(2)]
    weights = np.array([0.6, 0.1, 0.1, 0.1, 0.1])
    bearings = np.array([np.arctan2(x[1], x[0]) for x in points])
    predicted = bearings[0] + np.sum(weights * wrap(bearings - bearings[0]))
    dz = wrap(bearings - predicted)
    dx = np.array(points) - m
    s = np.sum(weights * dz * dz) + SIGMA_BEARING**2
    gain = (weights[:, None] * dx * dz[:, None]).sum(0) / s
    return m + gain * wrap(z - predicted), p - np.outer(gain, gain) * s


def exact_moments(m, p, z, rng, rays=400, steps=400):
    theta = z + SIGMA_BEARING * rng.standard_normal(rays)  # rays drawn from the bearing's likelihood
    r = np.linspace(0.0, np.linalg.norm(m) + 8.0 * np.sqrt(np.trace(p)), steps)[1:]
    u = np.stack([np.cos(theta), np.sin(theta)], 1)
    d = u[:, None, :] * r[None, :, None] - m
    density = np.exp(-0.5 * np.einsum("nri,ij,nrj->nr", d, np.linalg.inv(p), d)) * r[None, :]
    ray_weight = density.sum(1)
    mean_r = (density * r).sum(1) / ray_weight
    mean_r2 = (density * r**2).sum(1) / ray_weight
    w = ray_weight / ray_weight.sum()
    mean = (w[:, None] * u * mean_r[:, None]).sum(0)
    second = (w[:, None, None] * u[:, :, None] * u[:, None, :] * mean_r2[:, None, None]).sum(0)
    return mean, second - np.outer(mean, mean)


def main(trials="300", *distances):
    rng = np.random.default_rng(7)
    print("| distance to the receiver | in prior stds | unscented: NEES | squared error (m²) | trace (m²) "
          "| exact moments: NEES | squared error (m²) | trace (m²) |")
    print("|---|---|---|---|---|---|---|---|")
    for distance in [float(d) for d in distances] or DISTANCES:
        m, p = np.array([float(distance), 0.0]), np.eye(2) * SIGMA_POSITION**2
        rows = {"unscented": [], "exact": []}
        for _ in range(int(trials)):
            x = rng.multivariate_normal(m, p)
            z = np.arctan2(x[1], x[0]) + SIGMA_BEARING * rng.standard_normal()
            for name, (mean, cov) in (("unscented", unscented_update(m, p, z)), ("exact", exact_moments(m, p, z, rng))):
                e = x - mean
                rows[name].append((e @ np.linalg.solve(cov, e), e @ e, np.trace(cov)))
        u, x = np.mean(rows["unscented"], 0), np.mean(rows["exact"], 0)
        print(f"| {distance:g} m | {distance / SIGMA_POSITION:.1f} | {u[0]:.2f} | {u[1]:.1f} | {u[2]:.1f} | {x[0]:.2f} | {x[1]:.1f} | {x[2]:.1f} |")
    return 0


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["--sigma-deg"]:
        SIGMA_BEARING = np.deg2rad(float(args[1]))
        args = args[2:]
    sys.exit(main(*args))
