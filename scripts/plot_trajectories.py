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

# The isac package from PYTHONPATH, else from this checkout's build tree.
sys.path.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python"))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

import isac  # noqa: E402
from isac._plot import LEARNED, STYLES, label, order_key, save_figure  # noqa: E402
from isac._stats import mean_ci95  # noqa: E402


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
        if algorithm in LEARNED:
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

    fig, (ax2d, axz) = plt.subplots(1, 2, figsize=(13, 6),
                                    gridspec_kw={"width_ratios": [1.1, 1]})
    algorithms = sorted(shown, key=order_key)
    _, users, user_uav, targets, target_uav, _ = shown[algorithms[0]]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    uavs = max(int(max(user_uav.max(), target_uav.max())) + 1,
               max(shown[a][0].shape[0] for a in algorithms))
    for u in range(uavs):
        c = colours[u % len(colours)]
        for nodes, mask, marker in ((users, user_uav == u, "o"), (targets, target_uav == u, "^")):
            mine = nodes[mask]
            ax2d.scatter(mine[:, 0], mine[:, 1], marker=marker, color=c, edgecolors="k",
                         linewidths=0.5, s=24)
    any_rejected = False
    for a, algorithm in enumerate(algorithms):
        traj, rejected = shown[algorithm][0], shown[algorithm][5]
        any_rejected |= rejected
        for u in range(traj.shape[0]):
            c = colours[u % len(colours)]
            style = STYLES[a % len(STYLES)]
            width = 0.8 if rejected else 1.6
            ax2d.plot(traj[u, :, 0], traj[u, :, 1], style, color=c, lw=width)
            axz.plot(range(traj.shape[1]), traj[u, :, 2], style, color=c, lw=width)
            if rejected:
                ax2d.plot(traj[u, -1, 0], traj[u, -1, 1], "x", color=c)
    # Proxy handles: colour means the UAV (with its users and targets), line
    # style the algorithm, so each is explained once and in neutral grey
    # where it is not the colour that carries the meaning.
    uav_handles = [Line2D([], [], color=colours[u % len(colours)], lw=6, label=f"UAV {u + 1}")
                   for u in range(uavs)]
    node_handles = [Line2D([], [], linestyle="", marker=m, color="0.6", markeredgecolor="k",
                           markeredgewidth=0.5, label=name)
                    for m, name in (("o", "users"), ("^", "targets"))]
    if any_rejected:
        node_handles.append(Line2D([], [], linestyle="", marker="x", color="0.3",
                                   label="end of a rejected flight"))
    style_handles = []
    for a, algorithm in enumerate(algorithms):
        rejected = shown[algorithm][5]
        name = label(algorithm)
        if algorithm in LEARNED:
            name += ": learner's flight" + (" (rejected by the BCD)" if rejected else "")
        style_handles.append(Line2D([], [], color="0.2", linestyle=STYLES[a % len(STYLES)],
                                    lw=0.8 if rejected else 1.6, label=name))
    colour_legend = ax2d.legend(handles=uav_handles + node_handles, fontsize=7,
                                title="colour: UAV, its users and targets", title_fontsize=7,
                                loc="upper left", bbox_to_anchor=(0.0, -0.12), ncol=2)
    ax2d.add_artist(colour_legend)
    ax2d.legend(handles=style_handles, fontsize=7, title="line style: algorithm",
                title_fontsize=7, loc="upper right", bbox_to_anchor=(1.0, -0.12))
    axz.legend(handles=style_handles + uav_handles, fontsize=7,
               title="line style: algorithm; colour: UAV", title_fontsize=7,
               loc="upper left", bbox_to_anchor=(0.0, -0.12), ncol=2)
    axz.set_xlabel("slot n")
    axz.set_ylabel("altitude (m)")
    axz.grid(True, alpha=0.3)
    ax2d.set_xlabel("x (m)")
    ax2d.set_ylabel("y (m)")
    ax2d.set_aspect("equal", adjustable="datalim")
    ax2d.grid(True, alpha=0.3)
    fig.suptitle(f"UAV trajectories, realization {realization}")
    print(f"realization drawn: {realization}")
    save_figure(fig, stem)
    for algorithm in sorted(distances, key=order_key):
        d = distances[algorithm]
        m, ci = mean_ci95(d)
        print(f"{algorithm}: mean UAV-to-own-user distance {m:.1f} m +- {ci:.1f} (n={len(d)})")
    print(f"{stem}.png")


if __name__ == "__main__":
    main()
