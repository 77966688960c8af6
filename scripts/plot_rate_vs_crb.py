"""Fig. 1(b) of the paper: sum rate against the CRB threshold, one line per
algorithm (and per value of any other swept key), mean and 95% confidence
interval over realizations; beside it, the share of (slot, target) pairs
that meet their CRB.

usage: /usr/bin/python3 scripts/plot_rate_vs_crb.py RESULTS.h5 OUT_STEM
writes OUT_STEM.png and OUT_STEM.pdf"""
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import isac_results  # noqa: E402
from isac_results import mean_ci  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    path, stem = sys.argv[1], sys.argv[2]
    groups = defaultdict(lambda: defaultdict(lambda: ([], [])))
    with isac_results.Results(path) as r:
        rows = list(r.jobs())
        swept = list(r.swept_keys)
    if not rows:
        sys.exit(f"{path}: no finished jobs to plot")
    if "crb_threshold" not in swept:
        sys.exit(f"{path}: crb_threshold is not swept in this file")
    others = [k for k in swept if k != "crb_threshold"]
    for row in rows:
        key = (isac_results.order_key(row["algorithm"]), row["algorithm"],
               tuple(row[k] for k in others))
        rate, sat = groups[key][float(row["crb_threshold"])]
        rate.append(row["sum_rate"])
        sat.append(row["crb_satisfaction"])

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for key in sorted(groups):
        _, algorithm, values = key
        by_gamma = groups[key]
        name = isac_results.label(algorithm) + "".join(
            f", {k}={v}" for k, v in zip(others, values))
        gammas = sorted(by_gamma)
        stats = [mean_ci(by_gamma[g][0]) for g in gammas]
        sats = [mean_ci(by_gamma[g][1]) for g in gammas]
        n = len(by_gamma[gammas[0]][0])
        ax1.errorbar(gammas, [s[0] for s in stats], yerr=[s[1] for s in stats], marker="o",
                     capsize=3, label=f"{name} (n={n})")
        ax2.errorbar(gammas, [s[0] for s in sats], yerr=[s[1] for s in sats], marker="o",
                     capsize=3, label=name)
    ax1.set_xscale("log")
    ax1.set_xlabel("CRB threshold $\\Gamma$ (rad$^2$)")
    ax1.set_ylabel("sum rate over the horizon (bit/Hz)")
    ax1.grid(True, which="both", alpha=0.3)
    ax1.legend(fontsize=8)
    ax2.set_xscale("log")
    ax2.set_xlabel("CRB threshold $\\Gamma$ (rad$^2$)")
    ax2.set_ylabel("fraction of (slot, target) pairs meeting the CRB")
    ax2.set_ylim(0, 1.05)
    ax2.grid(True, which="both", alpha=0.3)
    fig.suptitle("Sum rate vs CRB threshold (mean and 95% CI over realizations)")
    isac_results.save_figure(fig, stem)
    print(f"{stem}.png")


if __name__ == "__main__":
    main()
