"""Fig. 1(b) of the paper: sum rate against the CRB threshold, one line per
algorithm (and per value of any other swept key), mean and 95% confidence
interval over realizations (isac summary's numbers); beside it, the share
of (slot, target) pairs that meet their CRB. Both panels are isac.plot with
x = crb_threshold.

usage: /usr/bin/python3 scripts/plot_rate_vs_crb.py RESULTS.h5 OUT_STEM
writes OUT_STEM.png and OUT_STEM.pdf"""
import os
import sys

# The isac package from PYTHONPATH, else from this checkout's build tree.
sys.path.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python"))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import isac  # noqa: E402
from isac._plot import save_figure  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    path, stem = sys.argv[1], sys.argv[2]
    r = isac.load(path)
    if not r.done.any():
        sys.exit(f"{path}: no finished jobs to plot")
    if "crb_threshold" not in r.swept_keys:
        sys.exit(f"{path}: crb_threshold is not swept in this file")
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.4))
    isac.plot(r, x="crb_threshold", metric="sum_rate", ax=ax1, logx=True)
    isac.plot(r, x="crb_threshold", metric="crb_satisfaction", ax=ax2, logx=True)
    ax1.set_title("sum rate", fontsize=10)
    ax2.set_title("CRB constraints met", fontsize=10)
    fig.suptitle("Sum rate vs CRB threshold (mean and 95% CI over realizations)")
    save_figure(fig, stem)
    print(f"{stem}.png")


if __name__ == "__main__":
    main()
