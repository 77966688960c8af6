"""Fig. 1(c) of the paper: the BCD objective against the iteration, one line
per algorithm and value of the swept key (P_max in the paper), mean and 95%
confidence interval over realizations. Colour says the swept value, line
style and marker the algorithm. A job that stopped early keeps its last
value (its objective no longer changes), so every line spans the longest
run.

usage: /usr/bin/python3 scripts/plot_convergence.py RESULTS.h5 OUT_STEM [ALGORITHM...]
(by default every BCD algorithm in the file: proposed, a2c, sca) writes
OUT_STEM.png and OUT_STEM.pdf"""
import os
import sys
from collections import defaultdict

# The isac package from PYTHONPATH, else from this checkout's build tree.
sys.path.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python"))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

import isac  # noqa: E402
from isac._plot import MARKERS, STYLES, key_text, label, order_key, save_figure  # noqa: E402
from isac._plot import sum_rate_axis  # noqa: E402
from isac._stats import mean_ci95  # noqa: E402


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    path, stem = sys.argv[1], sys.argv[2]
    wanted = sys.argv[3:] or ["proposed", "a2c", "sca"]
    r = isac.load(path)
    swept = list(r.swept_keys)
    jobs = r.jobs[r.jobs["done"] & r.jobs["algorithm"].isin(wanted)]
    histories = r.arrays("history") if len(jobs) else []
    curves = defaultdict(list)
    for row in jobs.to_dict("records"):
        history = [float(x) for x in histories[row["job"]]]
        if history:
            curves[(row["algorithm"], tuple(row[k] for k in swept))].append(history)
    if not curves:
        sys.exit(f"{path}: no finished {', '.join(wanted)} jobs to plot")
    algorithms = sorted({a for a, _ in curves}, key=lambda a: (order_key(a), a))
    values = sorted({v for _, v in curves})
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]

    def colour(a, v):
        # One colour per swept value, so that the curves of one P_max read
        # as a pair; with nothing swept, one per algorithm.
        i = values.index(v) if len(values) > 1 else algorithms.index(a)
        return colours[i % len(colours)]

    fig, ax = plt.subplots(figsize=(7.5, 4.4))
    counts = set()
    for a, v in sorted(curves, key=lambda k: (algorithms.index(k[0]), values.index(k[1]))):
        runs = curves[(a, v)]
        counts.add(len(runs))
        length = max(len(h) for h in runs)
        padded = [h + [h[-1]] * (length - len(h)) for h in runs]
        stats = [mean_ci95([h[i] for h in padded]) for i in range(length)]
        s = algorithms.index(a)
        # Algorithms a little apart on x, so that the bars of two curves
        # starting at the same objective do not hide each other.
        dodge = 0.08 * (s - (len(algorithms) - 1) / 2)
        ax.errorbar([i + dodge for i in range(length)], [m for m, _ in stats], yerr=[h for _, h in stats],
                    color=colour(a, v), linestyle=STYLES[s % len(STYLES)],
                    marker=MARKERS[s % len(MARKERS)], markersize=5, capsize=3)
    # Proxy handles: the legend explains the two encodings once each rather
    # than listing every (algorithm, value) pair.
    handles = [Line2D([], [], color="0.3", linestyle=STYLES[i % len(STYLES)],
                      marker=MARKERS[i % len(MARKERS)], label=label(a))
               for i, a in enumerate(algorithms)]
    if len(values) > 1:
        handles += [Line2D([], [], color=colour(None, v), linewidth=6,
                           label=", ".join(key_text(k, x) for k, x in zip(swept, v)))
                    for v in values]
    n = min(counts) if len(counts) == 1 else f"{min(counts)}-{max(counts)}"
    ax.legend(handles=handles, fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0),
              borderaxespad=0, title=f"n = {n} realizations", title_fontsize=8)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("BCD iteration (0 = BFWOT start)")
    ax.set_ylabel("objective: " + sum_rate_axis(r))
    ax.grid(True, alpha=0.3)
    ax.set_title("BCD convergence (mean and 95% CI over realizations)", fontsize=11)
    save_figure(fig, stem)
    print(f"{stem}.png")


if __name__ == "__main__":
    main()
