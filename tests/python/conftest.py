"""Shared fixtures of the isac package's tests: the `isac` binary (ISAC_BINARY,
else build/isac), the package (PYTHONPATH, else build/python) and a small
swept sweep run once by the command line."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BINARY = os.environ.get("ISAC_BINARY", str(ROOT / "build" / "isac"))
if not any(Path(p, "isac", "__init__.py").exists() for p in sys.path if p):
    sys.path.insert(0, str(ROOT / "build" / "python"))

# Two swept keys, one of them a per-UAV list, and two algorithms: every kind
# of column the tables have. A few seconds on 2 cores.
SWEEP = """realizations = 3
seed = 5
slots = 20
horizon = 20
end = [300, 250, 150]
algorithms = ["fixed", "bfwot"]
crb_threshold = [1e-6, 5e-6]
users_per_uav = [[3, 4, 5], [2, 2, 2]]
"""

# A scenario small enough for a bfwot job in a fraction of a second: six
# slots over a short straight line, a capped closed-form FP.
SMALL = {
    "slots": 6,
    "horizon": 6.0,
    "start": [0.0, 250.0, 150.0],
    "end": [60.0, 250.0, 150.0],
    "bf_comm_step": "closed_form",
    "bf_max_iterations": 5,
}


def isac_cli(*args, check=True):
    """Runs `isac ARGS`; returns the CompletedProcess (text)."""
    done = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"isac {' '.join(map(str, args))}: exit {done.returncode}\n"
                             f"{done.stderr}")
    return done


def cli_error(done):
    """The message of a refused command: its one stderr line without `isac: error: `."""
    assert done.returncode == 2, done.stderr
    return done.stderr.strip().removeprefix("isac: error: ")


@pytest.fixture(scope="session")
def sweep(tmp_path_factory):
    """(job file, results file) of SWEEP, run by the command line."""
    d = tmp_path_factory.mktemp("sweep")
    job = d / "sweep.toml"
    job.write_text(SWEEP)
    out = d / "sweep.h5"
    isac_cli("run", job, "-o", out, "--quiet", "--threads", "2")
    return job, out
