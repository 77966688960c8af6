"""isac.plot: a metric of a results file against one swept key, and the
names, labels and file formats the figure scripts (scripts/plot_*.py)
share. matplotlib is imported by the functions that draw, so that
``import isac`` stays cheap."""
import math

from ._errors import InputError

# How the figures name and order the algorithms (the paper's legend).
LABELS = {"proposed": "Proposed (BCD, DDPG)", "a2c": "BCD with A2C", "sca": "SCA (BCD, model-based)",
          "bfwot": "BFWOT", "twobf": "TWOBF", "fixed": "fixed (straight line, fixed beams)"}
ORDER = ["proposed", "a2c", "sca", "bfwot", "twobf", "fixed"]
# Algorithms whose trajectory comes from a learner (learned_trajectory is its own flight).
LEARNED = ("proposed", "a2c", "twobf")

# Axis labels of the keys a figure is most often drawn against; any other
# key is labelled by its job-file name.
KEY_AXIS = {"crb_threshold": "CRB threshold $\\Gamma$ (rad$^2$)",
            "p_max_dbm": "$P_{max}$ (dBm)", "uavs": "UAVs $U$", "slots": "slots $N$",
            "antennas": "antennas $M$", "horizon": "horizon $T$ (s)",
            "energy_budget": "energy budget $E_{th}$ (J)"}
# How a key's value reads in a legend: (symbol, unit).
KEY_LEGEND = {"crb_threshold": ("$\\Gamma$", "rad$^2$"), "p_max_dbm": ("P_max", "dBm"),
              "energy_budget": ("E_th", "J"), "horizon": ("T", "s")}

# The per-job metrics isac.plot draws: the scalar results and energy_per_uav
# (a job's mean over its UAVs, as isac summary counts it).
METRIC_AXIS = {
    "mean_spectral_efficiency": "mean spectral efficiency (bit/s/Hz)",
    "crb_satisfaction": "fraction of (slot, target) pairs meeting the CRB",
    "worst_crb_margin": "worst CRB margin $(\\Gamma - CRB)/\\Gamma$",
    "energy_per_uav": "energy per UAV (J)",
    "learned_sum_rate": "learner's best sum rate over the {slots} slots (bit/Hz)",
}
# Metrics that are fractions: their axis never reaches beyond 1.
FRACTIONS = ("crb_satisfaction",)
STYLES = ["-", "--", ":", "-."]
MARKERS = ["o", "s", "^", "D", "v", "P"]


def label(algorithm):
    return LABELS.get(algorithm, algorithm)


def order_key(algorithm):
    return ORDER.index(algorithm) if algorithm in ORDER else len(ORDER)


def metrics():
    """The names isac.plot accepts as ``metric``."""
    from ._results import SCALARS

    return SCALARS + ("energy_per_uav",)


def slot_count(results):
    """N as text when every point has the same, else "N"."""
    slots = set(results.points["slots"]) if "slots" in results.points else set()
    return str(int(slots.pop())) if len(slots) == 1 else "N"


def sum_rate_axis(results):
    # bit/Hz, not bit/s/Hz: the rate summed over the slots, each weighted by
    # its duration tau; mean_spectral_efficiency is the per-second figure.
    return f"sum rate over the {slot_count(results)} slots (bit/Hz)"


def metric_axis(metric, results):
    if metric == "sum_rate":
        return sum_rate_axis(results)
    return METRIC_AXIS.get(metric, metric).format(slots=slot_count(results))


def key_axis(key):
    return KEY_AXIS.get(key, key)


def value_text(value):
    """A swept value as a legend or tick reads it: 5e-07 as 5x10^-7."""
    if isinstance(value, float) and value.is_integer() and abs(value) < 1e5:
        return str(int(value))
    if isinstance(value, float) and value != 0 and not 1e-3 <= abs(value) < 1e5:
        mantissa, exponent = f"{value:.3g}".split("e") if "e" in f"{value:.3g}" else (
            f"{value:.3g}", "0")
        exponent = int(exponent)
        return (f"$10^{{{exponent}}}$" if mantissa == "1"
                else f"${mantissa}\\times10^{{{exponent}}}$")
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, tuple):
        return "[" + ", ".join(value_text(v) for v in value) + "]"
    return str(value)


def key_text(key, value):
    """``key = value`` for a legend, in the paper's symbols and units where
    known: "P_max = 20 dBm"."""
    symbol, unit = KEY_LEGEND.get(key, (key, ""))
    return f"{symbol} = {value_text(value)}" + (f" {unit}" if unit else "")


def save_figure(fig, stem):
    """Writes STEM.png and STEM.pdf, the two formats every figure comes in."""
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(f"{stem}.{ext}", dpi=150, bbox_inches="tight")


def _count_text(counts):
    lo, hi = min(counts), max(counts)
    return f"n={lo}" if lo == hi else f"n={lo}-{hi}"


def _is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def plot(results, x, metric="sum_rate", ax=None, logx=False, status=None, interval="bars"):
    """Draws ``metric`` of ``results`` (an isac.Results or a path) against
    the swept key ``x``: one line per algorithm, and per value of every
    other swept key (labelled "key = value"), the mean over realizations
    with its 95 % Student-t interval (``interval``: "bars" or "band"), the
    numbers of Results.summary. ``status`` keeps only done jobs of that
    status. Draws on ``ax`` (default: a new figure's) and returns it. Raises
    isac.InputError for a key that is not swept, an unknown metric or a
    file without finished jobs."""
    from ._results import Results, load

    r = results if isinstance(results, Results) else load(results)
    if x not in r.swept_keys:
        swept = ", ".join(r.swept_keys) if r.swept_keys else "none"
        raise InputError(f"{r.path}: {x!r} is not a swept key (swept: {swept})")
    if metric not in metrics():
        raise InputError(f"unknown metric {metric!r} (one of {', '.join(metrics())})")
    if interval not in ("bars", "band"):
        raise InputError(f"interval must be 'bars' or 'band', got {interval!r}")
    if not r.done.any():
        raise InputError(f"{r.path}: no finished jobs to plot")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FixedLocator, NullFormatter, NullLocator

    if ax is None:
        _, ax = plt.subplots(figsize=(6.4, 4.2))
    others = [k for k in r.swept_keys if k != x]
    s = r.summary(by=["algorithm", *others, x], metrics=[metric], status=status)
    s = s[s["n"] > 0]
    # Positions on the x axis: the values themselves where they are
    # numbers, else their order in the file (lists, strings).
    values = list(dict.fromkeys(r.jobs[x][r.jobs["done"]].tolist()))
    numeric = all(_is_number(v) for v in values)
    if numeric:
        values.sort()
    position = {v: (v if numeric else i) for i, v in enumerate(values)}
    lines = {}
    for row in s.to_dict("records"):
        lines.setdefault((row["algorithm"], tuple(row[k] for k in others)), []).append(row)
    algorithms = sorted({a for a, _ in lines}, key=lambda a: (order_key(a), a))
    combos = list(dict.fromkeys(c for _, c in lines))  # first seen: the file's point order
    try:
        combos.sort()
    except TypeError:  # values that do not compare (a list beside a number) keep that order
        pass
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    lowest, highest = math.inf, -math.inf
    for key in sorted(lines, key=lambda k: (order_key(k[0]), k[0], combos.index(k[1]))):
        algorithm, combo = key
        rows = sorted(lines[key], key=lambda row: values.index(row[x]))
        xs = [position[row[x]] for row in rows]
        mean = [row[f"{metric}_mean"] for row in rows]
        half = [0.0 if math.isnan(row[f"{metric}_ci95"]) else row[f"{metric}_ci95"]
                for row in rows]
        lowest = min(lowest, *(m - h for m, h in zip(mean, half)))
        highest = max(highest, *(m + h for m, h in zip(mean, half)))
        a, c = algorithms.index(algorithm), combos.index(combo)
        name = ", ".join([label(algorithm)] + [key_text(k, v) for k, v in zip(others, combo)])
        style = dict(color=colours[a % len(colours)], linestyle=STYLES[c % len(STYLES)],
                     marker=MARKERS[c % len(MARKERS)],
                     label=f"{name} ({_count_text([row['n'] for row in rows])})")
        if interval == "bars":
            ax.errorbar(xs, mean, yerr=half, capsize=3, **style)
        else:
            ax.plot(xs, mean, **style)
            ax.fill_between(xs, [m - h for m, h in zip(mean, half)],
                            [m + h for m, h in zip(mean, half)], color=style["color"], alpha=0.2)
    if logx:
        ax.set_xscale("log")
    # Every swept value labelled, and nothing else: a log axis would label
    # only the powers of ten.
    ticks = [position[v] for v in values]
    ax.xaxis.set_major_locator(FixedLocator(ticks))
    ax.set_xticklabels([value_text(v) for v in values])
    ax.xaxis.set_minor_locator(NullLocator())
    ax.xaxis.set_minor_formatter(NullFormatter())
    if metric in FRACTIONS:
        top = min(highest, 1.0)
        span = max(top - lowest, 0.02)
        ax.set_ylim(lowest - 0.1 * span, top + 0.1 * span)
    ax.set_xlabel(key_axis(x))
    ax.set_ylabel(metric_axis(metric, r))
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=8)
    return ax
