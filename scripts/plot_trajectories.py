"""Fig. 1(a) of the paper: the UAVs' trajectories of one realization, every
algorithm in the file (the straight line of `bfwot`, `sca`, and the learners'
own flights of `proposed` and `a2c`), seen from above (2D) and as altitude
against the slot, with the users and targets. A learner's flight is its best
one (`learned_trajectory`); where the BCD rejected it (it differs from the
job's `trajectory`) it is drawn thin and marked "rejected". Also prints each
algorithm's mean distance from a UAV to its own users, over slots and
realizations (the paper's "closer to their users" claim), for the job's
trajectory and for the learner's own flight.

The realization drawn is REALIZATION, or by default the first one whose
straight line (`bfwot`) ends `ok`: one where every CRB can be met, so that
the drawing is not of an instance no algorithm can solve (where every flight
trades CRB penalties; docs/results.md). Without `bfwot` in the file, or with
no such realization, realization 0.

usage: /usr/bin/python3 scripts/plot_trajectories.py RESULTS.h5 OUT_STEM [REALIZATION]
writes OUT_STEM.png and OUT_STEM.pdf"""
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import isac_results  # noqa: E402

isac = isac_results.import_isac()

STYLES = ["-", "--", ":", "-."]


def owners(per_uav, count):
    """Owner UAV of each user or target, from the point's users_per_uav or
    targets_per_uav (nodes are stored UAV by UAV)."""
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
    shown = {}
    distances = defaultdict(list)
    r = isac.load(path)
    jobs = r.jobs[r.jobs["done"]]
    if len(sys.argv) == 4:
        realization = int(sys.argv[3])
    else:
        ok = jobs[(jobs["algorithm"] == "bfwot") & (jobs["status"] == "ok")]
        realization = int(ok["realization"].min()) if len(ok) else 0
    arrays = {name: r.arrays(name) for name in ("trajectory", "users", "targets")}
    learned_flights = r.arrays("learned_trajectory")
    points = r.points
    for row in jobs.to_dict("records"):
        job = row["job"]
        algorithm = row["algorithm"]
        traj = arrays["trajectory"][job]
        users = arrays["users"][job]
        point = points.iloc[row["point"]]
        user_uav = owners(point["users_per_uav"], len(users))
        distances[algorithm].append(mean_user_distance(traj, users, user_uav))
        learned = None
        if algorithm in isac_results.LEARNED:
            learned = learned_flights[job]
            distances[algorithm + " (learner's flight)"].append(
                mean_user_distance(learned, users, user_uav))
        if row["realization"] == realization and algorithm not in shown:
            targets = arrays["targets"][job]
            rejected = learned is not None and not np.array_equal(learned, traj)
            shown[algorithm] = (learned if learned is not None else traj, users, user_uav,
                                targets, owners(point["targets_per_uav"], len(targets)),
                                rejected)
    if not shown:
        sys.exit(f"{path}: no finished job of realization {realization} to plot")

    fig, (ax2d, axz) = plt.subplots(1, 2, figsize=(13, 5.5),
                                    gridspec_kw={"width_ratios": [1.1, 1]})
    algorithms = sorted(shown, key=isac_results.order_key)
    _, users, user_uav, targets, target_uav, _ = shown[algorithms[0]]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for u in range(int(max(user_uav.max(), target_uav.max())) + 1):
        c = colours[u % len(colours)]
        for nodes, mask, marker, name in ((users, user_uav == u, "o", "users"),
                                          (targets, target_uav == u, "^", "targets")):
            mine = nodes[mask]
            ax2d.scatter(mine[:, 0], mine[:, 1], marker=marker, color=c, edgecolors="k",
                         linewidths=0.5, s=24, label=name if u == 0 else None)
    for a, algorithm in enumerate(algorithms):
        traj, rejected = shown[algorithm][0], shown[algorithm][5]
        for u in range(traj.shape[0]):
            c = colours[u % len(colours)]
            name = None
            if u == 0:
                name = isac_results.label(algorithm)
                if algorithm in isac_results.LEARNED:
                    name += ": learner's flight" + (" (rejected by the BCD)" if rejected else "")
            style = STYLES[a % len(STYLES)]
            width = 0.8 if rejected else 1.6
            ax2d.plot(traj[u, :, 0], traj[u, :, 1], style, color=c, lw=width, label=name)
            axz.plot(range(traj.shape[1]), traj[u, :, 2], style, color=c, lw=width, label=name)
            if rejected:
                ax2d.plot(traj[u, -1, 0], traj[u, -1, 1], "x", color=c)
    axz.set_xlabel("slot n")
    axz.set_ylabel("altitude (m)")
    axz.grid(True, alpha=0.3)
    ax2d.set_xlabel("x (m)")
    ax2d.set_ylabel("y (m)")
    ax2d.set_aspect("equal", adjustable="datalim")
    ax2d.grid(True, alpha=0.3)
    ax2d.legend(fontsize=7, title="colour: UAV and its users/targets", title_fontsize=7)
    fig.suptitle(f"UAV trajectories, realization {realization}")
    print(f"realization drawn: {realization}")
    isac_results.save_figure(fig, stem)
    for algorithm in sorted(distances, key=isac_results.order_key):
        d = distances[algorithm]
        m, ci = isac_results.mean_ci(d)
        print(f"{algorithm}: mean UAV-to-own-user distance {m:.1f} m +- {ci:.1f} (n={len(d)})")
    print(f"{stem}.png")


if __name__ == "__main__":
    main()
