"""Read an isac results file (docs/results-format.md) with h5py and numpy.

    import isac_results
    with isac_results.Results("out.h5") as r:
        rate = r.scalar("sum_rate")[r.done]              # done jobs only
        traj = r.array("trajectory", 0)                  # (U, N+1, 3), metres
        for row in r.jobs():                             # one dict per done job
            print(row["algorithm"], row["crb_threshold"], row["sum_rate"])
"""
import math

import h5py
import numpy as np

FORMAT = "isac-results"
SCALARS = (
    "sum_rate",
    "mean_spectral_efficiency",
    "crb_satisfaction",
    "worst_crb_margin",
    "violation_power",
    "violation_energy",
    "violation_speed",
    "violation_altitude",
    "violation_separation",
    "violation_endpoints",
    "rank_ratio",
    "infeasible_pairs",
    "learned_sum_rate",
)
ARRAYS = ("energy_per_uav", "trajectory", "slot_rates", "slot_crbs", "users", "targets", "history",
          "learned_trajectory")
# Algorithms whose trajectory comes from a learner (learned_trajectory is its own flight).
LEARNED = ("proposed", "a2c", "twobf")
STATUS = {0: "ok", 1: "crb_unmet", 2: "violated", 3: "failed"}


# Two-sided 97.5% quantiles of Student's t for 1..30 degrees of freedom.
_T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
         2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
         2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def mean_ci(xs):
    """Mean and half-width of the 95% t-interval (0 for a single value)."""
    n = len(xs)
    m = sum(xs) / n
    if n < 2:
        return m, 0.0
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    t = _T975[n - 2] if n - 1 <= 30 else 1.960
    return m, t * sd / math.sqrt(n)


# How the figures name and order the algorithms (the paper's legend).
LABELS = {"proposed": "Proposed (BCD, DDPG)", "a2c": "BCD with A2C", "sca": "SCA (BCD, model-based)",
          "bfwot": "BFWOT", "twobf": "TWOBF", "fixed": "fixed (straight line, fixed beams)"}
ORDER = ["proposed", "a2c", "sca", "bfwot", "twobf", "fixed"]


def label(algorithm):
    return LABELS.get(algorithm, algorithm)


def order_key(algorithm):
    return ORDER.index(algorithm) if algorithm in ORDER else len(ORDER)


def import_isac():
    """The isac package (docs/python.md): from PYTHONPATH if it is there,
    else from this checkout's build tree (build/python), which the figure
    scripts use so that scripts/reproduce.sh needs no PYTHONPATH."""
    import importlib
    import os
    import sys

    try:
        return importlib.import_module("isac")
    except ImportError:
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        sys.path.insert(0, os.path.join(root, "build", "python"))
        return importlib.import_module("isac")


def save_figure(fig, stem):
    """Writes STEM.png and STEM.pdf, the two formats every figure comes in."""
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(f"{stem}.{ext}", dpi=150)


def _text(values):
    return [v.decode() if isinstance(v, bytes) else str(v) for v in values]


class Results:
    """One results file, opened read-only. Rows whose `done` is False are not
    results yet (an unfinished or still running sweep)."""

    def __init__(self, path):
        self.path = path
        # locking=False: a running `isac run` holds the file's lock.
        self.file = h5py.File(path, "r", locking=False)
        fmt = self.file.attrs.get("format")
        if isinstance(fmt, bytes):
            fmt = fmt.decode()
        if fmt != FORMAT:
            self.file.close()
            raise ValueError(f"{path}: is not an isac results file")
        f = self.file
        self.algorithms = _text(f["algorithms"][()])
        self.swept_keys = _text(f["swept_keys"][()])
        # Per point: float64 for numeric keys, TOML text otherwise.
        self.points = {}
        for key in self.swept_keys:
            column = f["points"][key]
            values = column[()]
            self.points[key] = (
                np.array(_text(values), dtype=object)
                if h5py.check_string_dtype(column.dtype)
                else values
            )
        self.point_json = _text(f["point_json"][()])
        self.point = f["jobs/point"][()]
        self.realization = f["jobs/realization"][()]
        self.algorithm = f["jobs/algorithm"][()]
        self.done = f["results/done"][()].astype(bool)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.file.close()

    def close(self):
        self.file.close()

    @property
    def job_file_text(self):
        v = self.file["job_file_text"][()]
        return v.decode() if isinstance(v, bytes) else v

    def scalar(self, name):
        """A per-job float64 column (SCALARS), or 'status' (int32) or
        'wall_time_s' (from /timing, not reproducible)."""
        if name == "wall_time_s":
            return self.file["timing/wall_time_s"][()]
        if name not in SCALARS and name != "status":
            raise KeyError(name)
        return self.file["results"][name][()]

    def array(self, name, job):
        """Job `job`'s array, reshaped; history is cut to its valid length."""
        if name not in ARRAYS:
            raise KeyError(name)
        g = self.file["results"]
        begin, end = g[name + "_offset"][job : job + 2]
        values = g[name][begin:end]
        if name == "history":
            return values[: g["history_length"][job]]
        return values.reshape(g[name + "_shape"][job])

    def jobs(self):
        """One dict per done job: job, algorithm, realization, the swept keys'
        values, the scalars and the status name."""
        columns = {name: self.scalar(name) for name in SCALARS}
        status = self.scalar("status")
        for i in np.flatnonzero(self.done):
            p = self.point[i]
            row = {
                "job": int(i),
                "algorithm": self.algorithms[self.algorithm[i]],
                "realization": int(self.realization[i]),
            }
            for key in self.swept_keys:
                value = self.points[key][p]
                row[key] = value if isinstance(value, str) else float(value)
            for name in SCALARS:
                row[name] = float(columns[name][i])
            row["status"] = STATUS.get(int(status[i]), "unknown")
            yield row
