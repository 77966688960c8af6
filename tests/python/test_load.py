"""isac.load against the command line's readers: `isac export --csv` value for
value, `isac summary --json` number for number, on whole, shard and merged
files."""
import csv
import io
import json
import math

import numpy as np
import pytest

import isac
from conftest import SWEEP, isac_cli

SCALARS = ("sum_rate", "mean_spectral_efficiency", "crb_satisfaction", "worst_crb_margin",
           "violation_power", "violation_energy", "violation_speed", "violation_altitude",
           "violation_separation", "violation_endpoints", "rank_ratio", "infeasible_pairs",
           "learned_sum_rate")


def toml_value(text):
    import tomllib

    def tuples(v):
        return tuple(map(tuples, v)) if isinstance(v, list) else v

    return tuples(tomllib.loads("v = " + text)["v"])


def test_jobs_equal_export_csv_value_for_value(sweep):
    _, out = sweep
    r = isac.load(out)
    rows = list(csv.DictReader(io.StringIO(isac_cli("export", out, "--csv").stdout)))
    jobs = r.jobs
    assert len(jobs) == 24 and jobs["done"].all()
    assert len(rows) == len(jobs)
    assert jobs["crb_threshold"].dtype == np.float64
    assert isinstance(jobs["users_per_uav"].iloc[0], tuple)
    for row in rows:
        j = jobs.iloc[int(row["job"])]
        assert j["job"] == int(row["job"])
        assert j["algorithm"] == row["algorithm"]
        assert j["realization"] == int(row["realization"])
        assert j["status"] == row["status"]
        assert j["crb_threshold"] == float(row["crb_threshold"])
        assert j["users_per_uav"] == toml_value(row["users_per_uav"])
        for name in SCALARS:
            assert j[name] == float(row[name]), name


def summary_rows(out, *args):
    return json.loads(isac_cli("summary", out, "--json", *args).stdout)["rows"]


def same_interval(ours, row, metric):
    theirs = row[metric]
    if theirs["mean"] is None:
        assert math.isnan(ours[f"{metric}_mean"])
        return
    assert ours[f"{metric}_mean"] == theirs["mean"], metric
    if theirs["ci95_half_width"] is None:
        assert math.isnan(ours[f"{metric}_ci95"])
    else:
        assert ours[f"{metric}_ci95"] == theirs["ci95_half_width"], metric


@pytest.mark.parametrize("status", [None, "ok"])
def test_summary_equals_isac_summary_json(sweep, status):
    _, out = sweep
    cli = summary_rows(out, *(["--status", status] if status else []))
    ours = isac.load(out).summary(status=status)
    assert len(ours) == len(cli)
    for (_, o), c in zip(ours.iterrows(), cli):
        assert o["point"] == c["point"] and o["algorithm"] == c["algorithm"]
        assert o["crb_threshold"] == c["values"]["crb_threshold"]
        assert list(o["users_per_uav"]) == c["values"]["users_per_uav"]
        assert (o["jobs"], o["n"], o["not_ok"]) == (c["jobs"], c["n"], c["not_ok"])
        for metric in ("sum_rate", "crb_satisfaction", "energy_per_uav"):
            same_interval(o, c, metric)


def test_summary_by_other_columns_and_metrics(sweep):
    _, out = sweep
    s = isac.load(out).summary(by="algorithm", metrics=["sum_rate", "violation_power"])
    assert list(s["algorithm"]) == ["fixed", "bfwot"]  # the file's order
    assert list(s["n"]) == [12, 12]
    assert {"sum_rate_mean", "sum_rate_std", "sum_rate_ci95", "violation_power_mean"} <= set(s)


def test_points_arrays_xarray_and_provenance(sweep):
    job, out = sweep
    r = isac.load(out)
    assert len(r.points) == 4
    assert r.points["slots"].tolist() == [20] * 4
    assert r.points["users_per_uav"].iloc[1] == (2, 2, 2)
    # Three UAVs, 20 slots.
    assert r.array("trajectory", 0).shape == (3, 21, 3)
    assert r.array("slot_rates", 5).shape == (20,)
    assert r.array("energy_per_uav", 5).shape == (3,)
    history = r.array("history", 1)  # bfwot
    assert len(history) == r.jobs["history_length"][1] > 0
    assert r.array("slot_crbs", 0).shape[0] == 20
    everything = r.arrays("trajectory")
    assert len(everything) == 24
    assert np.array_equal(everything[7], r.array("trajectory", 7))

    x = r.to_xarray()
    assert x["sum_rate"].dims == ("crb_threshold", "users_per_uav", "realization", "algorithm")
    assert x.sizes["realization"] == 3
    jobs = r.jobs
    for i in (0, 5, 23):
        j = jobs.iloc[i]
        v = x["sum_rate"].isel(realization=int(j["realization"])).sel(
            crb_threshold=j["crb_threshold"], algorithm=j["algorithm"])
        v = v.isel(users_per_uav=0 if j["users_per_uav"] == (3, 4, 5) else 1)
        assert float(v) == j["sum_rate"]

    p = r.provenance
    assert p["job_file"]["text"] == SWEEP
    assert p["job_file"]["path"] == str(job)
    assert p["shard"] == {"index": 0, "count": 1, "job_begin": 0, "job_end": 24}
    assert len(p["runs"]) == 1 and p["runs"][0]["jobs_run"] == 24
    assert p["build"]["compiler"]


def test_a_shard_file_and_a_merged_file_load(sweep, tmp_path):
    job, whole = sweep
    shards = [tmp_path / f"s{i}.h5" for i in range(2)]
    for i, s in enumerate(shards):
        isac_cli("run", job, "-o", s, "--shard", f"{i}/2", "--quiet")
    merged = tmp_path / "merged.h5"
    isac_cli("merge", merged, *shards)

    first = isac.load(shards[0])
    p = first.provenance["shard"]
    assert (p["index"], p["count"], p["job_begin"]) == (0, 2, 0)
    assert 0 < p["job_end"] < 24
    assert first.jobs["done"].sum() == p["job_end"]
    assert not first.jobs["done"][p["job_end"]:].any()
    assert first.summary()["n"].sum() == p["job_end"]

    m, w = isac.load(merged), isac.load(whole)
    assert m.jobs["done"].all()
    columns = [c for c in w.jobs.columns if c != "wall_time_s"]
    assert m.jobs[columns].equals(w.jobs[columns])
    assert len(m.provenance["runs"]) == 2


def test_not_a_results_file_is_refused(tmp_path):
    with pytest.raises(isac.ResultsFileError, match="no such file"):
        isac.load(tmp_path / "missing.h5")
    bad = tmp_path / "bad.h5"
    bad.write_text("not hdf5")
    with pytest.raises(isac.ResultsFileError):
        isac.load(bad)
