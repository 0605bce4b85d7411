"""Scenario 1 of the paper from Python: FSTSMC tracking the helix, its metrics, a plot of the trajectory, and a
check of the gains (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/simulate_paper_s1.py [--t-end 40] [--out DIR]

Writes DIR/trajectory.png (default: the current directory) with matplotlib's Agg backend (no display needed).
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import uuvsmc  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--t-end", type=float, default=40.0, help="horizon, s (the paper runs 200 s)")
    parser.add_argument("--out", default=".", help="folder for trajectory.png")
    args = parser.parse_args()

    # The same run as `uuvsmc simulate paper-s1 --t-end T`: FSTSMC, no observer, CVODE.
    r = uuvsmc.simulate("paper-s1", t_end=args.t_end)
    rmse = r.metrics["tracking"]["rmse"]  # m for x, y, z; deg for phi, theta, psi
    print(f"{r.scenario.name} / {r.controller} / {r.observer}: {len(r)} samples in {r.wall_time_s:.3f} s")
    print("RMSE x, y, z (m):", ", ".join(f"{v:.4f}" for v in rmse[:3]))
    print("RMSE phi, theta, psi (deg):", ", ".join(f"{v:.4f}" for v in rmse[3:]))
    print("max |u| (N):", f"{np.max(np.abs(r.thrust)):.1f}", "saturated fraction:",
          r.metrics["thrust"]["saturation_fraction"])

    # The gains' stability conditions (audit mode: every condition of the paper with its margin).
    v = uuvsmc.verify(mode="audit")
    failing = [c.id for c in v.checks if not c.holds]
    print(f"verify (audit): {v.verdict}; conditions that fail: {', '.join(failing) or 'none'}")

    fig = plt.figure(figsize=(10, 4))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    ax.plot(r.eta_d[:, 0], r.eta_d[:, 1], r.eta_d[:, 2], "k--", label="reference")
    ax.plot(r.eta[:, 0], r.eta[:, 1], r.eta[:, 2], label="FSTSMC")
    ax.set_xlabel("x (m)"), ax.set_ylabel("y (m)"), ax.set_zlabel("z (m)")
    ax.invert_zaxis()  # NED: z down
    ax.legend()
    ax2 = fig.add_subplot(1, 2, 2)
    for i, name in enumerate("xyz"):
        ax2.plot(r.t, r.error[:, i], label=f"e_{name}")
    ax2.set_xlabel("t (s)"), ax2.set_ylabel("error (m)"), ax2.legend(), ax2.grid(True)
    fig.tight_layout()
    path = os.path.join(args.out, "trajectory.png")
    fig.savefig(path, dpi=80)
    print("wrote", path)


if __name__ == "__main__":
    main()
