"""isac.load: a results file (docs/results-format.md) as pandas and numpy.

Pure Python over h5py: every dataset is read whole, one call each, and
tables are built column by column with numpy, so a file of 100 000 jobs
loads in a fraction of a second. The file is opened read-only without
HDF5's lock for each read, so a sweep still running can be inspected (rows
whose ``done`` is False are not results yet) and nothing stays open."""
import json
import math
import os
import tomllib

import numpy as np

from ._errors import ResultsFileError

FORMAT = "isac-results"
FORMAT_VERSION = 1
# The per-job float64 results, in the file's (and `isac export`'s) order.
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
ARRAYS = ("energy_per_uav", "trajectory", "slot_rates", "slot_crbs", "users", "targets",
          "history", "learned_trajectory")
STATUSES = ("ok", "crb_unmet", "violated", "failed")
# What `isac summary` reports, in its order.
SUMMARY_METRICS = ("sum_rate", "crb_satisfaction", "energy_per_uav")


def _text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def _texts(values):
    return [_text(v) for v in values]


def _tuples(value):
    """Lists (of lists) as tuples: hashable, so usable as group keys."""
    if isinstance(value, list):
        return tuple(_tuples(v) for v in value)
    return value


def _parse_toml_value(text):
    try:
        return _tuples(tomllib.loads("v = " + text)["v"])
    except tomllib.TOMLDecodeError:
        return text


def _open(path):
    import h5py

    try:
        return h5py.File(path, "r", locking=False)
    except FileNotFoundError:
        raise ResultsFileError(f"{path}: cannot open the results file: no such file") from None
    except (OSError, IsADirectoryError) as e:
        raise ResultsFileError(f"{path}: cannot open the results file: {e}") from None


class Results:
    """One results file: ``jobs`` (a DataFrame, one row per job),
    ``points`` (every key at each point), ``array``/``arrays`` (the per-job
    arrays), ``summary``, ``to_xarray`` and ``provenance``.

    Everything but the arrays is read when the object is made; the arrays
    are read on demand."""

    def __init__(self, path):
        self.path = os.fspath(path)
        with _open(self.path) as f:
            self._read(f)

    # -- reading -----------------------------------------------------------

    def _read(self, f):
        fmt = f.attrs.get("format")
        if fmt is None or _text(fmt) != FORMAT:
            raise ResultsFileError(f"{self.path}: is not an isac results file")
        version = int(f.attrs.get("format_version", 0))
        if version > FORMAT_VERSION:
            raise ResultsFileError(
                f"{self.path}: has format version {version}; this isac reads {FORMAT_VERSION}")
        self.attrs = {k: (_text(v) if isinstance(v, (bytes, str)) else v.item()
                          if hasattr(v, "item") else v) for k, v in f.attrs.items()}
        self.algorithms = _texts(f["algorithms"][()])
        self.swept_keys = _texts(f["swept_keys"][()])
        self.realizations = int(f.attrs["realizations"])
        self.point_json = _texts(f["point_json"][()])
        self._job_file_text = _text(f["job_file_text"][()])
        self._points_raw = {}
        for key in self.swept_keys:
            column = f["points"][key]
            values = column[()]
            if values.dtype.kind in "OSU":
                self._points_raw[key] = [_parse_toml_value(t) for t in _texts(values)]
            else:
                self._points_raw[key] = values
        self.job_point = f["jobs/point"][()]
        self.job_realization = f["jobs/realization"][()]
        self.job_algorithm = f["jobs/algorithm"][()]
        r = f["results"]
        jobs = len(self.job_point)
        for name in SCALARS + ("status", "history_length", "done"):
            if r[name].shape != (jobs,):
                raise ResultsFileError(f"{self.path}: is damaged: /results/{name} has shape "
                                       f"{r[name].shape}, expected ({jobs},)")
        self._scalars = {name: r[name][()] for name in SCALARS}
        self.status_code = r["status"][()]
        self.history_length = r["history_length"][()]
        self.done = r["done"][()] == 1
        self.wall_time_s = f["timing/wall_time_s"][()]
        self._runs = ([json.loads(bytes(row).rstrip(b"\0")) for row in f["provenance/runs"][()]
                       if row.any()] if "provenance/runs" in f else [])
        self._jobs = None
        self._points = None

    @property
    def job_count(self):
        return len(self.job_point)

    @property
    def point_count(self):
        return len(self.point_json)

    @property
    def job_file_text(self):
        return self._job_file_text

    def scalar(self, name):
        """One per-job float64 result (SCALARS) as a numpy array, every job."""
        return self._scalars[name]

    # -- tables ------------------------------------------------------------

    def _swept_column(self, key):
        """One value per point: numbers as float64, or as int64 where the
        point's JSON holds an integer; other values parsed from their TOML
        text, lists as tuples."""
        raw = self._points_raw[key]
        if isinstance(raw, np.ndarray):
            first = json.loads(self.point_json[0]).get(key) if self.point_json else None
            if (isinstance(first, int) and not isinstance(first, bool)
                    and np.all(np.isfinite(raw)) and np.all(raw == np.round(raw))):
                return raw.astype(np.int64)
            return raw
        return _objects(raw)

    @property
    def jobs(self):
        """A DataFrame with one row per job (all of them; ``done`` says
        which are results): job, point, realization, algorithm, status (both
        categorical strings), done, the swept keys, every scalar result,
        history_length and wall_time_s."""
        if self._jobs is None:
            import pandas as pd

            columns = {
                "job": np.arange(self.job_count, dtype=np.int64),
                "point": self.job_point,
                "realization": self.job_realization,
                "algorithm": pd.Categorical.from_codes(self.job_algorithm, self.algorithms),
                "status": pd.Categorical.from_codes(self.status_code, STATUSES),
                "done": self.done,
            }
            for key in self.swept_keys:
                columns[key] = self._swept_column(key)[self.job_point]
            columns.update(self._scalars)
            columns["history_length"] = self.history_length
            columns["wall_time_s"] = self.wall_time_s
            self._jobs = pd.DataFrame(columns, copy=False)
        return self._jobs

    @property
    def points(self):
        """A DataFrame indexed by point: every job-file key's value at each
        point (defaults filled in), lists as tuples."""
        if self._points is None:
            import pandas as pd

            rows = [{k: _tuples(v) for k, v in json.loads(t).items()} for t in self.point_json]
            frame = pd.DataFrame(rows)
            frame.index.name = "point"
            self._points = frame
        return self._points

    # -- arrays ------------------------------------------------------------

    def _check_array(self, name):
        if name not in ARRAYS:
            raise KeyError(f"{name!r} is not a per-job array; the arrays are {', '.join(ARRAYS)}")

    def array(self, name, job):
        """Job ``job``'s array ``name`` (ARRAYS) in its recorded shape, e.g.
        trajectory as (U, N+1, 3); history cut to its valid length."""
        self._check_array(name)
        job = int(job)
        if not 0 <= job < self.job_count:
            raise IndexError(f"job {job} is out of range (the file has {self.job_count} jobs)")
        with _open(self.path) as f:
            g = f["results"]
            begin, end = g[name + "_offset"][job:job + 2]
            values = g[name][begin:end]
            if name == "history":
                return values[:g["history_length"][job]]
            return values.reshape(g[name + "_shape"][job])

    def arrays(self, name):
        """Every job's array ``name``, a list indexed by job; None for the
        jobs that are not done."""
        self._check_array(name)
        with _open(self.path) as f:
            g = f["results"]
            flat = g[name][()]
            offsets = g[name + "_offset"][()]
            shapes = g[name + "_shape"][()]
            out = [None] * self.job_count
            for i in np.flatnonzero(self.done):
                values = flat[offsets[i]:offsets[i + 1]]
                out[i] = (values[:self.history_length[i]] if name == "history"
                          else values.reshape(shapes[i]))
            return out

    def _energy_per_job(self):
        """Each job's mean over its UAVs of energy_per_uav, summed in UAV
        order as `isac summary` does; 0 for a job without UAVs."""
        with _open(self.path) as f:
            flat = f["results/energy_per_uav"][()]
            offsets = f["results/energy_per_uav_offset"][()]
        begin = offsets[:-1]
        counts = np.diff(offsets)
        total = np.zeros(self.job_count)
        for k in range(int(counts.max()) if len(counts) else 0):
            has = counts > k
            total[has] += flat[begin[has] + k]
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(counts > 0, total / np.maximum(counts, 1), 0.0)

    # -- statistics --------------------------------------------------------

    def summary(self, by=None, metrics=None, status=None):
        """Mean, sample std, n and 95 % Student-t half-width (``_ci95``) of
        each metric per group of done jobs: by default per (point,
        algorithm), the numbers of ``isac summary --json``; ``by`` names
        other columns of ``jobs`` to group by. ``metrics`` defaults to
        sum_rate, crb_satisfaction and energy_per_uav (a job's mean over
        its UAVs); any scalar column may be named. ``status`` (e.g. "ok")
        keeps only done jobs of that status, as ``--status``. ``jobs`` counts
        a group's planned jobs, ``not_ok`` its counted jobs whose status is
        not ok."""
        import pandas as pd

        from ._stats import mean_std_interval, student_t_quantile

        metrics = list(SUMMARY_METRICS if metrics is None else metrics)
        if status is not None and status not in STATUSES:
            raise ValueError(f"status must be one of {', '.join(STATUSES)}, got {status!r}")
        frame = self.jobs
        values = {}
        for m in metrics:
            if m == "energy_per_uav":
                values[m] = self._energy_per_job()
            elif m in frame.columns:
                values[m] = frame[m].to_numpy(dtype=np.float64)
            else:
                raise KeyError(f"{m!r} is not a column of jobs")
        default = by is None
        keys = ["point", "algorithm"] if default else ([by] if isinstance(by, str) else list(by))
        counted = self.done.copy()
        if status is not None:
            counted &= self.status_code == STATUSES.index(status)
        not_ok = self.status_code != 0
        t_by_n = {}
        rows = []
        groups = frame.groupby(keys, sort=True, observed=True).indices
        if default:  # point-major, then the file's algorithm order, as isac summary
            order = {name: i for i, name in enumerate(self.algorithms)}
            items = sorted(groups.items(), key=lambda kv: (kv[0][0], order[kv[0][1]]))
        else:
            items = list(groups.items())
        for key, index in items:
            index = np.sort(index)  # job order: the order isac summary adds in
            chosen = index[counted[index]]
            n = len(chosen)
            if n >= 2 and n not in t_by_n:
                t_by_n[n] = student_t_quantile(0.975, n - 1)
            t = t_by_n.get(n, 0.0)
            row = dict(zip(keys, key if isinstance(key, tuple) else (key,)))
            if default:
                point = row["point"]
                for k in self.swept_keys:
                    row[k] = self.jobs[k].iloc[index[0]]
                row = {"point": point, **{k: row[k] for k in self.swept_keys},
                       "algorithm": row["algorithm"]}
            row["jobs"] = len(index)
            row["n"] = n
            row["not_ok"] = int(np.count_nonzero(not_ok[chosen]))
            for m in metrics:
                mean, std, half = mean_std_interval(values[m][chosen], t)
                row[f"{m}_mean"] = mean
                row[f"{m}_std"] = std
                row[f"{m}_ci95"] = half
            rows.append(row)
        return pd.DataFrame(rows)

    # -- xarray ------------------------------------------------------------

    def _product_axes(self):
        """The swept keys as dimensions, when the points are their full
        cartesian product in point order (no [zip] groups); else None."""
        if not self.swept_keys:
            return None
        labels, sizes = [], []
        for key in self.swept_keys:
            column = self._swept_column(key)
            distinct = list(dict.fromkeys(column.tolist()))
            labels.append(distinct)
            sizes.append(len(distinct))
        if math.prod(sizes) != self.point_count:
            return None
        grid = np.indices(sizes).reshape(len(sizes), -1)
        for axis, key in enumerate(self.swept_keys):
            column = self._swept_column(key).tolist()
            expected = [labels[axis][i] for i in grid[axis]]
            if column != expected:
                return None
        return labels, sizes

    def to_xarray(self):
        """The scalar results (and status, done) as an xarray.Dataset with
        dims (the swept keys, or ``point`` where [zip] groups link them),
        realization, algorithm; NaN where a job is not done. Per-UAV list
        values label their axis by their TOML text."""
        import xarray as xr

        P, R, A = self.point_count, self.realizations, len(self.algorithms)
        axes = self._product_axes()
        if axes is None:
            point_dims, point_shape = ["point"], [P]
            coords = {"point": np.arange(P)}
            for key in self.swept_keys:
                coords[key] = ("point", self._coordinate(self._swept_column(key)))
        else:
            labels, point_shape = axes
            point_dims = list(self.swept_keys)
            coords = {k: self._coordinate(_objects(v) if isinstance(v[0], (tuple, str))
                                          else np.array(v))
                      for k, v in zip(self.swept_keys, labels)}
        dims = point_dims + ["realization", "algorithm"]
        shape = point_shape + [R, A]
        coords["realization"] = np.arange(R)
        coords["algorithm"] = list(self.algorithms)
        data = {}
        for name in SCALARS:
            v = np.where(self.done, self._scalars[name], np.nan)
            data[name] = (dims, v.reshape(shape))
        data["status"] = (dims, np.array(STATUSES, dtype=object)[self.status_code].reshape(shape))
        data["done"] = (dims, self.done.reshape(shape))
        return xr.Dataset(data, coords=coords, attrs={"file": self.path})

    @staticmethod
    def _coordinate(column):
        if column.dtype == object:
            return np.array([v if isinstance(v, str) else _toml_text(v) for v in column],
                            dtype=object)
        return column

    # -- provenance --------------------------------------------------------

    @property
    def provenance(self):
        """Where the file came from: the build that created it, the job
        file (path, text, FNV-1a hash), the shard, and every run's record."""
        a = self.attrs
        job_hash = int(a.get("job_file_hash", 0))
        return {
            "engine_version": a.get("engine_version"),
            "build": {
                "version": a.get("build_version"),
                "dirty": bool(a.get("build_dirty", 0)),
                "compiler": a.get("build_compiler"),
                "flags": a.get("build_flags"),
            },
            "job_file": {
                "path": a.get("job_file_path"),
                "text": self._job_file_text,
                "hash": job_hash,
                "hash_hex": f"{job_hash:016x}",
            },
            "seed": int(a.get("seed", 0)),
            "shard": {
                "index": int(a.get("shard_index", 0)),
                "count": int(a.get("shard_count", 1)),
                "job_begin": int(a.get("shard_job_begin", 0)),
                "job_end": int(a.get("shard_job_end", self.job_count)),
            },
            "runs": self._runs,
        }

    def __repr__(self):
        return (f"<isac.Results {self.path!r}: {int(self.done.sum())}/{self.job_count} jobs "
                f"done, {self.point_count} points x {self.realizations} realizations x "
                f"{len(self.algorithms)} algorithms>")


def _objects(values):
    """A 1-D object array of `values`, tuples kept whole (np.array would
    make a tuple of numbers a second dimension)."""
    out = np.empty(len(values), dtype=object)
    for i, v in enumerate(values):
        out[i] = v
    return out


def _toml_text(value):
    if isinstance(value, tuple):
        return "[" + ", ".join(_toml_text(v) for v in value) + "]"
    if isinstance(value, str):
        return json.dumps(value)
    return repr(value)


def load(path):
    """Reads a results file of ``isac run`` (whole, shard or merged)."""
    return Results(path)
