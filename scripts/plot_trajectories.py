"""Fig. 1(a) of the paper: the UAVs' trajectories of one realization, every
algorithm in the file (DDPG-based `proposed` and `a2c` in the paper's
figure), seen from above (2D) and in 3D, with the users and targets. Also
prints each algorithm's mean distance from a UAV to its own users, over
slots and realizations (the paper's "closer to their users" claim).

usage: /usr/bin/python3 scripts/plot_trajectories.py RESULTS.h5 OUT_STEM [REALIZATION]
writes OUT_STEM.png and OUT_STEM.pdf"""
import json
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import isac_results  # noqa: E402

STYLES = ["-", "--", ":", "-."]


def owners(point_json, key, count):
    """Owner UAV of each user or target, from the point's users_per_uav or
    targets_per_uav (nodes are stored UAV by UAV)."""
    per_uav = json.loads(point_json)[key]
    return np.array([u for u, c in enumerate(per_uav) for _ in range(c)][:count])


def mean_user_distance(trajectory, users, owners):
    """Mean 3D distance from each UAV to its own users over slots 1..N."""
    d = []
    for u in range(trajectory.shape[0]):
        mine = users[owners == u]
        for o in trajectory[u, 1:]:
            d.extend(np.sqrt(((mine - o[:2]) ** 2).sum(axis=1) + o[2] ** 2))
    return float(np.mean(d))


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    path, stem = sys.argv[1], sys.argv[2]
    realization = int(sys.argv[3]) if len(sys.argv) == 4 else 0
    shown = {}
    distances = defaultdict(list)
    with isac_results.Results(path) as r:
        for row in r.jobs():
            job = row["job"]
            traj = r.array("trajectory", job)
            users = r.array("users", job)
            point = r.point_json[r.point[job]]
            user_uav = owners(point, "users_per_uav", len(users))
            distances[row["algorithm"]].append(mean_user_distance(traj, users, user_uav))
            if row["realization"] == realization and row["algorithm"] not in shown:
                targets = r.array("targets", job)
                shown[row["algorithm"]] = (traj, users, user_uav, targets,
                                           owners(point, "targets_per_uav", len(targets)))
    if not shown:
        sys.exit(f"{path}: no finished job of realization {realization} to plot")

    fig = plt.figure(figsize=(12, 5))
    ax2d = fig.add_subplot(1, 2, 1)
    ax3d = fig.add_subplot(1, 2, 2, projection="3d")
    algorithms = sorted(shown, key=isac_results.order_key)
    _, users, user_uav, targets, target_uav = shown[algorithms[0]]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for u in range(int(max(user_uav.max(), target_uav.max())) + 1):
        c = colours[u % len(colours)]
        for nodes, mask, marker, name in ((users, user_uav == u, "o", "users"),
                                          (targets, target_uav == u, "^", "targets")):
            mine = nodes[mask]
            ax2d.scatter(mine[:, 0], mine[:, 1], marker=marker, color=c, edgecolors="k",
                         linewidths=0.5, s=24, label=name if u == 0 else None)
            ax3d.scatter(mine[:, 0], mine[:, 1], 0, marker=marker, color=c, s=14)
    for a, algorithm in enumerate(algorithms):
        traj = shown[algorithm][0]
        for u in range(traj.shape[0]):
            c = colours[u % len(colours)]
            name = f"{isac_results.label(algorithm)}" if u == 0 else None
            style = STYLES[a % len(STYLES)]
            ax2d.plot(traj[u, :, 0], traj[u, :, 1], style, color=c, label=name)
            ax3d.plot(traj[u, :, 0], traj[u, :, 1], traj[u, :, 2], style, color=c)
    ax2d.set_xlabel("x (m)")
    ax2d.set_ylabel("y (m)")
    ax2d.set_aspect("equal", adjustable="datalim")
    ax2d.grid(True, alpha=0.3)
    ax2d.legend(fontsize=8, title="colour: UAV and its users/targets")
    ax3d.set_xlabel("x (m)")
    ax3d.set_ylabel("y (m)")
    ax3d.set_zlabel("altitude (m)")
    fig.suptitle(f"UAV trajectories, realization {realization}")
    isac_results.save_figure(fig, stem)
    for algorithm in sorted(distances, key=isac_results.order_key):
        d = distances[algorithm]
        m, ci = isac_results.mean_ci(d)
        print(f"{algorithm}: mean UAV-to-own-user distance {m:.1f} m +- {ci:.1f} (n={len(d)})")
    print(f"{stem}.png")


if __name__ == "__main__":
    main()
