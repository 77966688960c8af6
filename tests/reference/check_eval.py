"""Runs `isac eval` on random cases and compares every output with the
independent reference of model_reference.py to 1e-8 relative.

usage: check_eval.py ISAC_BINARY [--cases N] [--seed S]
A fixed seed makes CI repeatable; --seed random draws fresh, unseen cases."""
import argparse
import json
import math
import random
import subprocess
import sys
import time

import model_reference as ref


def rc(rng):
    return [rng.gauss(0, 0.7), rng.gauss(0, 0.7)]


def make_case(rng):
    U = rng.randint(1, 4)
    M = rng.randint(1, 5)
    V = rng.randint(1, 6)
    K = rng.randint(0, 4)
    params = {}
    if rng.random() < 0.5:
        params["noise_dbm"] = rng.uniform(-120, -90)
        params["alpha0_db"] = rng.uniform(-80, -60)
        params["kappa"] = rng.uniform(0.1, 2)
        params["horizon"] = T = rng.uniform(10, 100)
        params["slots"] = N = rng.randint(2, 100)
        # `params` is a scenario that must pass the job-file checks across
        # keys: the default straight line (500 m, climbing up to 10 m in one
        # slot) must be flyable in T seconds. Speeds enter no eval output.
        params["speed_max"] = max(20.0, 1.01 * 500 / T)
        params["speed_max_3d"] = max(20.0, 1.01 * math.hypot(500, 10 * N) / T)
    case = {
        "params": params,
        "uavs": [[rng.uniform(0, 500), rng.uniform(0, 500), rng.uniform(150, 200)] for _ in range(U)],
        "users": [[rng.uniform(0, 500), rng.uniform(0, 500)] for _ in range(V)],
        "user_uav": [rng.randrange(U) for _ in range(V)],
        "targets": [[rng.uniform(0, 500), rng.uniform(0, 500)] for _ in range(K)],
        "target_uav": [rng.randrange(U) for _ in range(K)],
        "nlos_user": [[[rc(rng) for _ in range(M)] for _ in range(V)] for _ in range(U)],
        "nlos_echo": [[[rc(rng) for _ in range(M)] for _ in range(M)] for _ in range(K)],
        "g": [[rc(rng) for _ in range(M)] for _ in range(V)],
    }
    isens = []
    for _ in range(K):  # random PSD: B B^H, scaled to a fraction of a watt
        b = [[complex(*rc(rng)) for _ in range(M)] for _ in range(M)]
        s = rng.uniform(0.01, 0.5) / M
        isens.append([[[v.real, v.imag] for v in
                       [s * sum(b[i][r] * b[j][r].conjugate() for r in range(M)) for j in range(M)]]
                      for i in range(M)])
    case["isens"] = isens
    if K and rng.random() < 0.3:  # a target right below its UAV
        u = case["target_uav"][0]
        case["targets"][0] = case["uavs"][u][:2]
    if rng.random() < 0.7:
        N = rng.randint(1, 60)
        case["trajectory"] = [[[rng.uniform(0, 500), rng.uniform(0, 500), rng.uniform(150, 200)]
                               for _ in range(N + 1)] for _ in range(U)]
    return case


def close(a, b, tol=1e-8):
    if a is None or b is None:
        return a is None and b is None
    return abs(a - b) <= tol * max(abs(a), abs(b), 1e-300)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("isac")
    ap.add_argument("--cases", type=int, default=40)
    ap.add_argument("--seed", default="1")
    args = ap.parse_args()
    seed = int(time.time_ns() % 2**31) if args.seed == "random" else int(args.seed)
    rng = random.Random(seed)
    bad = 0
    for i in range(args.cases):
        case = make_case(rng)
        out = subprocess.run([args.isac, "eval", "-"], input=json.dumps(case), text=True,
                             capture_output=True)
        if out.returncode != 0:
            print(f"case {i}: isac eval failed: {out.stderr.strip()}")
            bad += 1
            continue
        got = json.loads(out.stdout)
        want = ref.evaluate(case)
        for key, vals in want.items():
            if len(got.get(key, [])) != len(vals):
                print(f"case {i}: {key}: length {len(got.get(key, []))} != {len(vals)}")
                bad += 1
                continue
            for j, (g, w) in enumerate(zip(got[key], vals)):
                if not close(g, w):
                    print(f"case {i}: {key}[{j}]: isac {g!r} reference {w!r}")
                    bad += 1
        if "energy_flight" in got and "trajectory" not in case:
            bad += 1
    print(f"seed {seed}: {args.cases} cases, {bad} mismatches")
    print(f"{args.cases - min(bad, args.cases)} passed, {min(bad, args.cases)} failed")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
