"""The Python package's load benchmark of docs/performance.md ("Python:
loading results"): `import isac`, and isac.load(FILE).jobs on the 100k-job
`fixed` sweep of experiments/bench/sweep_100k.toml, each in a fresh
interpreter (cold: numpy, pandas and h5py imported on the way) and then
repeated in one interpreter (warm).

    PYTHONPATH=build/python /usr/bin/python3 experiments/bench/bench_load.py \\
        [--isac build/isac] [--file /tmp/isac-bench-load/sweep_100k.h5] [--repeat 5]

The results file is made first when missing (about a minute on 2 cores)."""
import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def fresh(code):
    """Seconds printed by `code` in a new interpreter of this one."""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env=os.environ)
    return float(out.stdout.split()[-1])


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--isac", default=str(ROOT / "build" / "isac"))
    p.add_argument("--file", default="/tmp/isac-bench-load/sweep_100k.h5")
    p.add_argument("--repeat", type=int, default=5)
    a = p.parse_args()
    path = Path(a.file)
    if not path.exists():
        path.parent.mkdir(parents=True, exist_ok=True)
        print(f"making {path} with isac run (about a minute on 2 cores) ...", file=sys.stderr)
        subprocess.run([a.isac, "run", str(ROOT / "experiments" / "bench" / "sweep_100k.toml"),
                        "-o", str(path), "--resume", "--quiet", "--threads", "2"], check=True)

    timer = "import time; t = time.perf_counter(); "
    imports = [fresh(timer + "import isac; print(time.perf_counter() - t)")
               for _ in range(a.repeat)]
    cold = [fresh(timer + f"import isac; n = len(isac.load({str(path)!r}).jobs); "
                  "print(time.perf_counter() - t)") for _ in range(a.repeat)]

    import isac

    isac.load(path).jobs  # imports pandas and h5py once
    warm = []
    for _ in range(a.repeat):
        t = time.perf_counter()
        jobs = isac.load(path).jobs
        warm.append(time.perf_counter() - t)
    print(f"file: {path} ({len(jobs)} jobs, {path.stat().st_size / 2**20:.0f} MiB)")
    for name, xs in (("import isac", imports), ("isac.load(FILE).jobs, fresh interpreter", cold),
                     ("isac.load(FILE).jobs, warm", warm)):
        print(f"{name}: median {statistics.median(xs):.3f} s, min {min(xs):.3f} s "
              f"({len(xs)} runs)")


if __name__ == "__main__":
    main()
