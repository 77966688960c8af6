"""isac.run: `isac run` in-process, through the same library call as the
command line (engine/run/run_job_file.hpp)."""
import os

from ._errors import InputError
from ._toml import job_toml

# How a job given as a dict is named in messages and in the results file.
DICT_JOB_NAME = "<dict>"


def run(job, out, threads=None, resume=False, force=False, progress=True, shard=None,
        strict=False):
    """Runs every job of ``job`` into the results file ``out`` and returns
    isac.load(out).

    ``job`` is a job-file path or a dict of job-file keys; a dict is written
    as TOML text (isac.job_toml) and read by the engine's own job-file
    reader, so it is checked like a file and refused with the same one-line
    messages (isac.JobFileError), naming it ``<dict>``. ``threads`` (1 to
    1024; None: all cores), ``resume``, ``force``, ``shard`` ("I/N") and
    ``strict`` are the flags of ``isac run``; ``progress=False`` is
    ``--quiet``. Progress, warnings and the closing line go to the process's
    stderr, as the command line writes them.

    The sweep runs in C++ with the GIL released. Ctrl-C (SIGINT) stops it
    between jobs: the jobs done so far stay in ``out`` and KeyboardInterrupt
    is raised; ``resume=True`` later completes the file."""
    from . import _core

    if threads is None:
        threads = 0
    elif isinstance(threads, bool) or not isinstance(threads, int) or not 1 <= threads <= 1024:
        raise InputError(f"threads must be an integer from 1 to 1024, got {threads!r}")
    if isinstance(job, dict):
        job_file, job_text = DICT_JOB_NAME, job_toml(job)
    elif isinstance(job, (str, os.PathLike)):
        job_file, job_text = os.fspath(job), None
    else:
        raise TypeError(f"job must be a job-file path or a dict, got {type(job).__name__}")
    out = os.fspath(out)
    _core.run(job_file, job_text, out, threads=threads, resume=bool(resume), force=bool(force),
              progress=bool(progress), shard=shard, strict=bool(strict))
    from ._results import load

    return load(out)
