"""A metric of a results file against one swept key (isac.plot): one line
per algorithm and per value of every other swept key, mean and 95 %
Student-t interval over realizations.

usage: /usr/bin/python3 scripts/plot.py RESULTS.h5 STEM --x KEY [--metric METRIC] [--logx]
                                        [--band] [--status STATUS]
writes STEM.png and STEM.pdf and prints STEM.png; a key that is not swept or
an unknown metric is a one-line error with exit code 2"""
import argparse
import os
import sys

# The isac package from PYTHONPATH, else from this checkout's build tree.
sys.path.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python"))
import isac  # noqa: E402
from isac._plot import save_figure  # noqa: E402

PROG = "plot.py"


def main():
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("results", metavar="RESULTS.h5")
    parser.add_argument("stem", metavar="STEM", help="writes STEM.png and STEM.pdf")
    parser.add_argument("--x", required=True, metavar="KEY", help="the swept key on the x axis")
    parser.add_argument("--metric", default="sum_rate", help="a per-job result (default sum_rate)")
    parser.add_argument("--logx", action="store_true", help="logarithmic x axis")
    parser.add_argument("--band", action="store_true", help="intervals as bands, not error bars")
    parser.add_argument("--status", help="only jobs of this status (ok, crb_unmet, ...)")
    a = parser.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    try:
        if a.status is not None and a.status not in ("ok", "crb_unmet", "violated", "failed"):
            raise isac.InputError(f"unknown status {a.status!r} (ok, crb_unmet, violated, failed)")
        isac.plot(a.results, x=a.x, metric=a.metric, ax=ax, logx=a.logx, status=a.status,
                  interval="band" if a.band else "bars")
    except isac.InputError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        sys.exit(2)
    ax.set_title("mean and 95 % CI over realizations", fontsize=10)
    save_figure(fig, a.stem)
    print(f"{a.stem}.png")


if __name__ == "__main__":
    main()
