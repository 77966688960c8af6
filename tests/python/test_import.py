"""`import isac` is cheap: the heavy modules wait until a function needs them."""
import subprocess
import sys
import time

from conftest import ROOT

HEAVY = ("pandas", "xarray", "h5py", "numpy", "matplotlib", "isac._core")


def test_import_loads_no_heavy_module_and_is_fast():
    code = ("import sys, time; t = time.perf_counter(); import isac; "
            "print(time.perf_counter() - t); "
            f"print(' '.join(m for m in {HEAVY!r} if m in sys.modules))")
    started = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env={"PYTHONPATH": ":".join(p for p in sys.path if p)}).stdout.split("\n")
    assert float(out[0]) < 0.5
    assert out[1] == ""
    assert time.perf_counter() - started < 5  # the whole interpreter, generously


def test_the_package_names_its_entry_points():
    import isac

    for name in ("load", "run", "eval", "solve_sdpa", "solve_sdp", "plot", "beamforming",
                 "job_toml", "Results", "JobFileError"):
        assert hasattr(isac, name), name
    assert issubclass(isac.JobFileError, ValueError)
    assert issubclass(isac.ResultsFileError, isac.InputError)
    assert str(ROOT)  # conftest put the package on the path
