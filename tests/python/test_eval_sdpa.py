"""isac.eval and isac.solve_sdpa against `isac eval` and `isac sdp --json`."""
import json
import random
import sys

import numpy as np
import pytest

import isac
from conftest import ROOT, cli_error, isac_cli

sys.path.insert(0, str(ROOT / "tests" / "reference"))
from check_eval import make_case  # noqa: E402  (the reference test's random cases)

SDPA = ROOT / "data" / "sdplib" / "truss1.dat-s"


def test_eval_equals_the_cli_json(tmp_path):
    rng = random.Random(20261223)
    for k in range(8):
        case = make_case(rng)
        path = tmp_path / f"case{k}.json"
        path.write_text(json.dumps(case))
        expected = json.loads(isac_cli("eval", path).stdout)
        assert isac.eval(case) == expected
        # numpy arrays wherever the JSON takes lists.
        arrays = {key: np.asarray(v) if isinstance(v, list) and v and key != "params" else v
                  for key, v in case.items()}
        assert isac.eval(arrays) == expected


def test_eval_bad_input_raises_the_cli_message(tmp_path):
    case = make_case(random.Random(3))
    case["uavs"] = "somewhere"
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(case))
    expected = cli_error(isac_cli("eval", path, check=False))
    with pytest.raises(isac.EvalInputError) as e:
        isac.eval(case)
    assert str(e.value) == expected.replace(str(path), "<dict>")


def test_solve_sdpa_equals_isac_sdp_json():
    expected = json.loads(isac_cli("sdp", SDPA, "--json").stdout)
    for problem in (SDPA, str(SDPA), SDPA.read_text()):
        got = isac.solve_sdpa(problem)
        for key in ("status", "objective", "primal_objective", "dual_objective", "iterations",
                    "reduced_constraints", "combined_certificates"):
            assert got[key] == expected[key], key
    loose = json.loads(isac_cli("sdp", SDPA, "--json", "--eps", "1e-4").stdout)
    assert isac.solve_sdpa(SDPA, eps=1e-4)["iterations"] == loose["iterations"]


def test_solve_sdpa_bad_input_raises_the_cli_message(tmp_path):
    bad = tmp_path / "bad.dat-s"
    bad.write_text("1\n1\n1\n1.0\n0 1 1 1 x\n")
    expected = cli_error(isac_cli("sdp", bad, check=False))
    with pytest.raises(isac.SdpaError) as e:
        isac.solve_sdpa(bad)
    assert str(e.value) == expected
    with pytest.raises(isac.InputError, match="--eps"):
        isac.solve_sdpa(bad, eps=0)
