"""isac: the multi-UAV ISAC engine from Python (docs/python.md).

    import isac
    r = isac.run({"realizations": 20, "algorithms": ["fixed"],
                  "crb_threshold": [1e-6, 1e-5]}, "out.h5")
    r.jobs                  # pandas DataFrame, one row per job
    r.summary()             # the numbers of `isac summary --json`
    isac.load("out.h5").array("trajectory", 0)   # (U, N+1, 3)
    isac.plot(r, x="crb_threshold")               # matplotlib Axes
    isac.beamforming({"uavs": 2}, my_flight, 0)   # the engine's beams for a flight

Importing the package is cheap: pandas, xarray, h5py, matplotlib and the
engine's extension module (isac._core) are loaded by the functions that
need them.
"""
from ._errors import EvalInputError, InputError, JobFileError, ResultsFileError, SdpaError
from ._toml import job_toml

__all__ = [
    "load", "Results", "run", "eval", "solve_sdpa", "solve_sdp", "plot", "beamforming",
    "job_toml",
    "InputError", "JobFileError", "ResultsFileError", "EvalInputError", "SdpaError",
]


def load(path):
    """Reads a results file of ``isac run`` (whole, shard or merged) as an
    isac.Results."""
    from ._results import load as _load

    return _load(path)


def __getattr__(name):
    # Results only on first use: its module needs numpy.
    if name == "Results":
        from ._results import Results

        return Results
    raise AttributeError(f"module 'isac' has no attribute {name!r}")


def run(job, out, threads=None, resume=False, force=False, progress=True, shard=None,
        strict=False):
    """Runs a sweep in-process, as ``isac run JOB -o OUT``, and returns
    isac.load(out). See isac._run.run."""
    from ._run import run as _run

    return _run(job, out, threads=threads, resume=resume, force=force, progress=progress,
                shard=shard, strict=strict)


def eval(inputs):  # noqa: A001 - the name of the `isac eval` command
    """One slot's metrics from explicit inputs, as ``isac eval``. See
    isac._eval.evaluate."""
    from ._eval import evaluate

    return evaluate(inputs)


def solve_sdpa(problem, eps=1e-7, max_iters=100000, reduce=True):
    """Solves an SDPA sparse problem (a path or the file's text), as
    ``isac sdp --json``. See isac._eval.solve_sdpa."""
    from ._eval import solve_sdpa as _solve

    return _solve(problem, eps=eps, max_iters=max_iters, reduce=reduce)


def solve_sdp(c, F, blocks=None, eps=1e-7, max_iters=100000, reduce=True):
    """Solves an SDPA problem given as arrays (c, and F_0..F_m per block:
    numpy or scipy.sparse) as solve_sdpa solves its file. See
    isac._eval.solve_sdp."""
    from ._eval import solve_sdp as _solve

    return _solve(c, F, blocks=blocks, eps=eps, max_iters=max_iters, reduce=reduce)


def plot(results, x, metric="sum_rate", ax=None, logx=False, status=None, interval="bars"):
    """A metric against one swept key, one line per algorithm (and per value
    of the other swept keys), mean and 95 % Student-t interval; returns the
    matplotlib Axes. See isac._plot.plot."""
    from ._plot import plot as _plot

    return _plot(results, x, metric=metric, ax=ax, logx=logx, status=status, interval=interval)


def beamforming(params, trajectory, realization=0):
    """bfwot's beamforming and the engine's scoring for a given trajectory
    (U, N+1, 3) on realization ``realization`` of ``params``. See
    isac._beamforming.beamforming."""
    from ._beamforming import beamforming as _beamforming

    return _beamforming(params, trajectory, realization)
