"""Runs a small sweep with `isac run` and every figure script on its results:
each must exit 0 and write a PNG and a PDF that are real images, and the
trajectory script must report a distance for every algorithm; scripts/plot.py
must draw a swept key and refuse one that is not swept.

usage: /usr/bin/python3 tests/scripts/check_plots.py ISAC_BINARY ALGORITHM [ALGORITHM ...]"""
import os
import subprocess
import sys
import tempfile

SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts")
# The isac package from PYTHONPATH (ctest sets it), else from the build tree.
sys.path.append(os.path.join(SCRIPTS, "..", "build", "python"))
import isac  # noqa: E402

# Small enough for seconds: few slots, few realizations, tiny networks.
JOB = """realizations = 3
seed = 11
algorithms = [{algorithms}]
slots = 6
horizon = 6.0
start = [0.0, 250.0, 150.0]
end = [60.0, 250.0, 150.0]
rl_episodes = 2
rl_hidden = 16
bcd_max_iterations = 2
bf_comm_step = "closed_form"
bf_max_iterations = 5
crb_threshold = [1e-6, 5e-6]
p_max_dbm = [25.0, 30.0]
"""


def run(args):
    done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(args)} failed ({done.returncode}):\n{done.stderr}")
    return done.stdout


def check_figure(stem):
    for ext, magic in (("png", b"\x89PNG"), ("pdf", b"%PDF")):
        path = f"{stem}.{ext}"
        with open(path, "rb") as f:
            head = f.read(4)
        if head != magic or os.path.getsize(path) < 1000:
            sys.exit(f"{path}: not a {ext} image")


def check_default_realization(results, stem):
    """Without a realization the script draws the first one whose straight
    line ends ok (realization 0 if there is none or no bfwot)."""
    jobs = isac.load(results).jobs
    ok = jobs[jobs["done"] & (jobs["algorithm"] == "bfwot") & (jobs["status"] == "ok")]
    expected = int(ok["realization"].min()) if len(ok) else 0
    out = run([sys.executable, os.path.join(SCRIPTS, "plot_trajectories.py"), results, stem])
    if f"realization drawn: {expected}" not in out:
        sys.exit(f"plot_trajectories.py should draw realization {expected}:\n{out}")


def check_generic_plot(results, stem):
    """scripts/plot.py draws any swept key, and refuses one that is not
    swept with a one-line error and exit code 2."""
    plot = os.path.join(SCRIPTS, "plot.py")
    run([sys.executable, plot, results, stem, "--x", "p_max_dbm", "--metric", "crb_satisfaction"])
    check_figure(stem)
    done = subprocess.run([sys.executable, plot, results, stem, "--x", "uavs"],
                          capture_output=True, text=True)
    lines = done.stderr.strip().splitlines()
    if done.returncode != 2 or len(lines) != 1 or "'uavs' is not a swept key" not in lines[0]:
        sys.exit(f"plot.py --x uavs should fail with one line and exit code 2, got "
                 f"{done.returncode}:\n{done.stderr}")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    isac, algorithms = sys.argv[1], sys.argv[2:]
    with tempfile.TemporaryDirectory() as tmp:
        job = os.path.join(tmp, "job.toml")
        with open(job, "w") as f:
            f.write(JOB.format(algorithms=", ".join(f'"{a}"' for a in algorithms)))
        results = os.path.join(tmp, "out.h5")
        run([isac, "run", job, "-o", results, "--quiet", "--threads", "2"])
        python = sys.executable
        stem = os.path.join(tmp, "rate")
        run([python, os.path.join(SCRIPTS, "plot_rate_vs_crb.py"), results, stem])
        check_figure(stem)
        stem = os.path.join(tmp, "convergence")
        run([python, os.path.join(SCRIPTS, "plot_convergence.py"), results, stem, algorithms[0]])
        check_figure(stem)
        stem = os.path.join(tmp, "trajectories")
        out = run([python, os.path.join(SCRIPTS, "plot_trajectories.py"), results, stem, "1"])
        check_figure(stem)
        for a in algorithms:
            if f"{a}: mean UAV-to-own-user distance" not in out:
                sys.exit(f"plot_trajectories.py printed no distance for {a}:\n{out}")
        if "realization drawn: 1" not in out:
            sys.exit(f"plot_trajectories.py did not draw the realization asked for:\n{out}")
        check_default_realization(results, stem)
        check_generic_plot(results, os.path.join(tmp, "generic"))
    print("figures written and checked for", ", ".join(algorithms))


if __name__ == "__main__":
    main()
