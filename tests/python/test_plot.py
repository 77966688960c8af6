"""isac.plot and scripts/plot.py on a small sweep run by isac.run: a line
per algorithm and other swept value with the summary's means and
intervals, every swept value labelled, and one-line refusals of a key that
is not swept or an unknown metric."""
import subprocess
import sys

import matplotlib
import numpy as np
import pytest

import isac
from conftest import ROOT, SMALL

matplotlib.use("Agg")

JOB = {
    **SMALL,
    "realizations": 3,
    "seed": 3,
    "algorithms": ["fixed", "bfwot"],
    "crb_threshold": [1e-6, 5e-6, 2e-5],
    "p_max_dbm": [25.0, 30.0],
}
PLOT = str(ROOT / "scripts" / "plot.py")


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    return isac.run(JOB, tmp_path_factory.mktemp("plot") / "plot.h5", threads=2, progress=False)


def test_one_line_per_algorithm_and_other_value_with_the_summary_numbers(results):
    import matplotlib.pyplot as plt

    ax = isac.plot(results, x="crb_threshold", logx=True)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["BFWOT, P_max = 25 dBm (n=3)", "BFWOT, P_max = 30 dBm (n=3)",
                      "fixed (straight line, fixed beams), P_max = 25 dBm (n=3)",
                      "fixed (straight line, fixed beams), P_max = 30 dBm (n=3)"]
    s = results.summary(by=["algorithm", "p_max_dbm", "crb_threshold"], metrics=["sum_rate"])
    expected = s[(s.algorithm == "bfwot") & (s.p_max_dbm == 25.0)].sort_values("crb_threshold")
    line = ax.containers[0][0]  # the first errorbar's data line
    assert np.array_equal(line.get_xdata(), [1e-6, 5e-6, 2e-5])
    assert np.array_equal(line.get_ydata(), expected.sum_rate_mean)
    # Every swept threshold labelled, not only the powers of ten.
    assert list(ax.get_xticks()) == [1e-6, 5e-6, 2e-5]
    assert [t.get_text() for t in ax.get_xticklabels()] == [
        "$10^{-6}$", "$5\\times10^{-6}$", "$2\\times10^{-5}$"]
    assert ax.get_ylabel() == "sum rate over the 6 slots (bit/Hz)"
    plt.close("all")


def test_bands_on_a_given_axes_and_a_path(results):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    assert isac.plot(results.path, x="p_max_dbm", metric="crb_satisfaction", ax=ax,
                     interval="band") is ax
    assert len(ax.collections) == 6  # a band per (algorithm, threshold) line
    low, high = ax.get_ylim()
    assert high <= 1.1 and low >= -0.1 - 1e-12
    plt.close(fig)


def test_bad_key_metric_or_interval_raise_input_error(results):
    with pytest.raises(isac.InputError, match=r"'uavs' is not a swept key \(swept: "
                                              r"crb_threshold, p_max_dbm\)"):
        isac.plot(results, x="uavs")
    with pytest.raises(isac.InputError, match="unknown metric 'rate'"):
        isac.plot(results, x="p_max_dbm", metric="rate")
    with pytest.raises(isac.InputError, match="interval must be"):
        isac.plot(results, x="p_max_dbm", interval="shade")


def test_the_script_writes_png_and_pdf_and_refuses_in_one_line(results, tmp_path):
    stem = tmp_path / "rate"
    done = subprocess.run([sys.executable, PLOT, results.path, str(stem), "--x", "crb_threshold",
                           "--logx", "--metric", "mean_spectral_efficiency"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout == f"{stem}.png\n"
    assert (tmp_path / "rate.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "rate.pdf").read_bytes()[:4] == b"%PDF"
    for args, message in ((["--x", "slots"], "'slots' is not a swept key"),
                          (["--x", "p_max_dbm", "--metric", "rate"], "unknown metric 'rate'")):
        done = subprocess.run([sys.executable, PLOT, results.path, str(stem), *args],
                              capture_output=True, text=True)
        assert done.returncode == 2
        lines = done.stderr.splitlines()
        assert len(lines) == 1 and lines[0].startswith("plot.py: error: ") and message in lines[0]
