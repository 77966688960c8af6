"""isac.beamforming against isac.run: on the straight line it is the
`bfwot` job of the same params and realization, to the last bit; off it,
another finite score; and inputs of the wrong shape or a swept key are
refused with one-line messages."""
import math

import numpy as np
import pytest

import isac
from conftest import SMALL

PARAMS = {**SMALL, "realizations": 2, "seed": 13, "algorithms": ["bfwot"]}


@pytest.fixture(scope="module")
def bfwot(tmp_path_factory):
    return isac.run(PARAMS, tmp_path_factory.mktemp("bf") / "bfwot.h5", threads=2, progress=False)


def test_the_straight_line_reproduces_the_bfwot_job(bfwot):
    for job in bfwot.jobs.itertuples():
        line = bfwot.array("trajectory", job.job)
        out = isac.beamforming(PARAMS, line, job.realization)
        assert out["sum_rate"] == job.sum_rate
        assert out["status"] == job.status
        for name in ("crb_satisfaction", "worst_crb_margin", "violation_power", "rank_ratio",
                     "infeasible_pairs", "mean_spectral_efficiency"):
            assert out[name] == getattr(job, name), name
        for name in ("slot_rates", "slot_crbs", "energy_per_uav", "users", "targets", "history",
                     "trajectory"):
            assert np.array_equal(out[name], bfwot.array(name, job.job)), name


def test_the_beams_and_powers_have_the_slots_shapes(bfwot):
    out = isac.beamforming(PARAMS, bfwot.array("trajectory", 0), 0)
    users, targets = len(out["users"]), len(out["targets"])
    assert out["user_beams"].shape == (6, 3, users) and out["user_beams"].dtype == complex
    assert out["sensing_covariances"].shape == (6, targets, 3, 3)
    assert out["slot_powers"].shape == (6, 3)
    assert list(out["user_uav"]) == sorted(out["user_uav"]) and len(out["target_uav"]) == targets
    # A UAV's power is its beams' energy: ||g_v||^2 of its users and tr I_k of its targets.
    g, s = out["user_beams"], out["sensing_covariances"]
    for u in range(3):
        expected = ((np.abs(g[:, :, out["user_uav"] == u]) ** 2).sum(axis=(1, 2))
                    + np.trace(s[:, out["target_uav"] == u], axis1=2, axis2=3).real.sum(axis=1))
        assert np.allclose(out["slot_powers"][:, u], expected, rtol=1e-9)


def test_a_flight_off_the_line_scores_differently(bfwot):
    line = bfwot.array("trajectory", 0)
    flight = line.copy()
    flight[:, 1:-1, 1] -= 40.0  # every UAV 40 m south between the endpoints
    out = isac.beamforming(PARAMS, flight, 0)
    assert math.isfinite(out["sum_rate"]) and out["sum_rate"] != bfwot.jobs.sum_rate[0]
    assert np.array_equal(out["trajectory"], flight)
    assert out["sum_rate"] == pytest.approx(out["slot_rates"].sum(), rel=1e-12)


def test_bad_input_is_refused_in_one_line(bfwot):
    line = bfwot.array("trajectory", 0)
    with pytest.raises(isac.InputError, match=r"trajectory has shape \(2, 7, 3\); the params need "
                                              r"\(uavs, slots \+ 1, 3\) = \(3, 7, 3\)"):
        isac.beamforming(PARAMS, line[:2], 0)
    with pytest.raises(ValueError, match=r"it must be \(U, N\+1, 3\)"):
        isac.beamforming(PARAMS, line[:, :, :2], 0)
    bad = line.copy()
    bad[1, 3, 2] = np.nan
    with pytest.raises(isac.InputError, match=r"trajectory\[1, 3\] is not a finite position"):
        isac.beamforming(PARAMS, bad, 0)
    with pytest.raises(isac.JobFileError, match="crb_threshold is swept"):
        isac.beamforming({**PARAMS, "crb_threshold": [1e-6, 1e-5]}, line, 0)
    with pytest.raises(isac.JobFileError, match="crb_treshold"):
        isac.beamforming({**PARAMS, "crb_treshold": 1e-6}, line, 0)
    with pytest.raises(isac.InputError, match="realization must be >= 0"):
        isac.beamforming(PARAMS, line, -1)
