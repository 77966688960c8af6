"""Fig. 1(c) of the paper: the BCD objective against the iteration, one line
per value of the swept key (P_max in the paper), mean and 95% confidence
interval over realizations. A job that stopped early keeps its last value
(its objective no longer changes), so every line spans the longest run.

usage: /usr/bin/python3 scripts/plot_convergence.py RESULTS.h5 OUT_STEM [ALGORITHM...]
(by default every BCD algorithm in the file: proposed, a2c, sca) writes
OUT_STEM.png and OUT_STEM.pdf"""
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

import isac_results  # noqa: E402
from isac_results import mean_ci  # noqa: E402

isac = isac_results.import_isac()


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
            key = (isac_results.order_key(row["algorithm"]), row["algorithm"])
            curves[key + tuple(row[k] for k in swept)].append(history)
    if not curves:
        sys.exit(f"{path}: no finished {', '.join(wanted)} jobs to plot")
    styles = ["-", "--", ":", "-."]
    algorithms = sorted({k[:2] for k in curves})

    fig, ax = plt.subplots(figsize=(6, 4))
    for key in sorted(curves):
        algorithm, values = key[1], key[2:]
        runs = curves[key]
        length = max(len(h) for h in runs)
        padded = [h + [h[-1]] * (length - len(h)) for h in runs]
        stats = [mean_ci([h[i] for h in padded]) for i in range(length)]
        name = ", ".join([isac_results.label(algorithm)] + [
            f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in zip(swept, values)])
        style = styles[algorithms.index(key[:2]) % len(styles)]
        ax.errorbar(range(length), [s[0] for s in stats], yerr=[s[1] for s in stats],
                    marker="o", capsize=3, linestyle=style, label=f"{name} (n={len(runs)})")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("BCD iteration (0 = BFWOT start)")
    ax.set_ylabel("objective: sum rate over the horizon (bit/Hz)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("BCD convergence: " + ", ".join(isac_results.label(a) for _, a in algorithms))
    isac_results.save_figure(fig, stem)
    print(f"{stem}.png")


if __name__ == "__main__":
    main()
