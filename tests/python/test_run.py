"""isac.run against `isac run`: the same datasets bit for bit, the same
refusals with the same messages, and Ctrl-C then resume=True ending as an
uninterrupted run."""
import _thread
import subprocess
import sys
import time

import numpy as np
import pytest

import isac
from conftest import ROOT, cli_error, isac_cli

JOB = {
    "realizations": 4,
    "seed": 7,
    "slots": 20,
    "horizon": 20,
    "end": [300, 250, 150],
    "algorithms": ["fixed"],
    "crb_threshold": [1e-6, 5e-6],
    "p_max_dbm": np.array([25, 30]),
}


def same_results(a, b):
    done = subprocess.run([sys.executable, str(ROOT / "tests" / "scripts" / "same_results.py"),
                           str(a), str(b)], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


def test_job_toml_is_job_file_text():
    text = isac.job_toml({"realizations": 2, "algorithms": ["fixed"], "p_max_dbm": [20, 30.5],
                          "zip": {"uavs": [2, 3], "crb_threshold": [1e-6, 1e-5]}})
    assert text == ('realizations = 2\nalgorithms = ["fixed"]\np_max_dbm = [20, 30.5]\n'
                    "[zip]\nuavs = [2, 3]\ncrb_threshold = [1e-06, 1e-05]\n")


def test_run_from_a_dict_equals_the_cli_run(tmp_path):
    job = tmp_path / "job.toml"
    job.write_text(isac.job_toml(JOB))
    cli_out = tmp_path / "cli.h5"
    isac_cli("run", job, "-o", cli_out, "--quiet", "--threads", "2")
    r = isac.run(JOB, tmp_path / "py.h5", threads=2, progress=False)
    assert isinstance(r, isac.Results) and r.jobs["done"].all() and len(r.jobs) == 16
    same_results(cli_out, tmp_path / "py.h5")
    assert r.provenance["job_file"]["path"] == "<dict>"
    # And from the file's path, over the existing output with force.
    again = isac.run(job, tmp_path / "py.h5", force=True, progress=False)
    assert again.provenance["job_file"]["path"] == str(job)
    same_results(cli_out, tmp_path / "py.h5")


def test_bad_input_raises_the_cli_message(tmp_path):
    bad = {"realizations": 2, "crb_treshold": 1e-6, "altitude_min": 300}
    job = tmp_path / "bad.toml"
    job.write_text(isac.job_toml(bad))
    expected = cli_error(isac_cli("run", job, "-o", tmp_path / "x.h5", check=False))
    with pytest.raises(isac.JobFileError) as e:
        isac.run(bad, tmp_path / "y.h5", progress=False)
    assert str(e.value) == expected.replace(str(job), "<dict>")
    assert "crb_treshold" in str(e.value) and isinstance(e.value, ValueError)
    with pytest.raises(isac.JobFileError) as e:
        isac.run(job, tmp_path / "y.h5", progress=False)
    assert str(e.value) == expected
    assert not (tmp_path / "y.h5").exists()


def test_an_existing_output_and_contradicting_flags_are_refused(tmp_path):
    out = tmp_path / "out.h5"
    isac.run(JOB, out, progress=False)
    job = tmp_path / "job.toml"
    job.write_text(isac.job_toml(JOB))
    for flags, kwargs, error in ((["--resume", "--force"], {"resume": True, "force": True},
                                  isac.InputError),
                                 ([], {}, isac.ResultsFileError),
                                 (["--shard", "3/2"], {"shard": "3/2"}, isac.InputError)):
        expected = cli_error(isac_cli("run", job, "-o", out, *flags, check=False))
        with pytest.raises(error) as e:
            isac.run(job, out, progress=False, **kwargs)
        assert str(e.value) == expected
    with pytest.raises(isac.InputError):
        isac.run(JOB, out, threads=0)


# Some seconds of `fixed` jobs on 2 cores: an interrupt after a fraction of
# it lands mid-sweep.
LONG = {"realizations": 3000, "seed": 11, "slots": 20, "horizon": 20, "end": [300, 250, 150]}


class InterruptOnProgress:
    """A terminal-like sys.stderr that presses Ctrl-C at the first progress
    line, so that the sweep is stopped with jobs done and jobs left whatever
    the machine's load (a timer could fire before the first job or after
    the last)."""

    def __init__(self):
        self.pressed = False

    def write(self, text):
        if "jobs/s" in text and not self.pressed:
            self.pressed = True
            _thread.interrupt_main()

    def flush(self):
        pass

    def isatty(self):
        return True


def test_keyboard_interrupt_keeps_the_results_and_resume_completes_them(tmp_path):
    job = tmp_path / "long.toml"
    job.write_text(isac.job_toml(LONG))
    whole = tmp_path / "whole.h5"
    isac_cli("run", job, "-o", whole, "--quiet", "--threads", "2")

    out = tmp_path / "out.h5"
    started = time.monotonic()
    saved, sys.stderr = sys.stderr, InterruptOnProgress()
    try:
        with pytest.raises(KeyboardInterrupt):
            isac.run(job, out, threads=2)
    finally:
        sys.stderr = saved
    stopped = isac.load(out)
    done = int(stopped.jobs["done"].sum())
    assert 0 < done < 3000, f"{done} jobs done after {time.monotonic() - started:.1f} s"
    assert stopped.provenance["runs"][0]["end"]  # the run's record was completed

    r = isac.run(job, out, resume=True, threads=2, progress=False)
    assert r.jobs["done"].all()
    assert r.provenance["runs"][1]["jobs_run"] == 3000 - done
    same_results(whole, out)


def test_messages_go_to_python_stderr_as_in_a_notebook(tmp_path, capfd):
    # A notebook shows sys.stderr, not file descriptor 2: capsys's stand-in
    # for it must receive the progress and the closing line, fd 2 nothing.
    sys_stderr = []

    class Stream:
        def write(self, text):
            sys_stderr.append(text)

        def flush(self):
            pass

    saved, sys.stderr = sys.stderr, Stream()
    try:
        isac.run(JOB, tmp_path / "a.h5")
        shown = "".join(sys_stderr)
        sys_stderr.clear()
        isac.run(JOB, tmp_path / "b.h5", progress=False)
    finally:
        sys.stderr = saved
    assert "jobs/s" in shown and "all 16 jobs in" in shown
    assert "jobs/s" not in "".join(sys_stderr)
    assert capfd.readouterr().err == ""


def test_a_failing_stderr_loses_the_messages_not_the_sweep(tmp_path):
    class Closed:
        def write(self, text):
            raise ValueError("I/O operation on closed file")

        def flush(self):
            pass

    saved, sys.stderr = sys.stderr, Closed()
    try:
        r = isac.run(JOB, tmp_path / "a.h5")
    finally:
        sys.stderr = saved
    assert r.jobs["done"].all()
