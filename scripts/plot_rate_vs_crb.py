"""Fig. 1(b) of the paper: sum rate against the CRB threshold, one line per
algorithm (and per value of any other swept key), mean and 95% confidence
interval over realizations (isac summary's numbers); beside it, the share
of (slot, target) pairs that meet their CRB.

usage: /usr/bin/python3 scripts/plot_rate_vs_crb.py RESULTS.h5 OUT_STEM
writes OUT_STEM.png and OUT_STEM.pdf"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import isac_results  # noqa: E402

isac = isac_results.import_isac()


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    path, stem = sys.argv[1], sys.argv[2]
    r = isac.load(path)
    if not r.done.any():
        sys.exit(f"{path}: no finished jobs to plot")
    if "crb_threshold" not in r.swept_keys:
        sys.exit(f"{path}: crb_threshold is not swept in this file")
    others = [k for k in r.swept_keys if k != "crb_threshold"]
    s = r.summary(by=["algorithm", *others, "crb_threshold"],
                  metrics=["sum_rate", "crb_satisfaction"])
    s = s[s["n"] > 0].fillna({"sum_rate_ci95": 0.0, "crb_satisfaction_ci95": 0.0})
    lines = {}
    for row in s.to_dict("records"):
        key = (isac_results.order_key(row["algorithm"]), row["algorithm"],
               tuple(row[k] for k in others))
        lines.setdefault(key, []).append(row)

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for key in sorted(lines):
        _, algorithm, values = key
        points = sorted(lines[key], key=lambda row: row["crb_threshold"])
        name = isac_results.label(algorithm) + "".join(
            f", {k}={v}" for k, v in zip(others, values))
        gammas = [p["crb_threshold"] for p in points]
        ax1.errorbar(gammas, [p["sum_rate_mean"] for p in points],
                     yerr=[p["sum_rate_ci95"] for p in points], marker="o", capsize=3,
                     label=f"{name} (n={points[0]['n']})")
        ax2.errorbar(gammas, [p["crb_satisfaction_mean"] for p in points],
                     yerr=[p["crb_satisfaction_ci95"] for p in points], marker="o", capsize=3,
                     label=name)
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
