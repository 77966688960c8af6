#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the quick sweep
# (experiments/quick.toml) and writes its figure and tables to results/.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target isac

mkdir -p results
build/isac run experiments/quick.toml -o results/quick.h5 --force
build/isac summary results/quick.h5 | tee results/quick_summary.txt
build/isac export results/quick.h5 --csv > results/quick.csv
/usr/bin/python3 scripts/plot_rate_vs_crb.py results/quick.h5 results/fig_rate_vs_crb >/dev/null

echo
echo "results/quick.h5             all results (docs/results-format.md)"
echo "results/quick_summary.txt    mean and 95% CI per parameter point"
echo "results/quick.csv            one row per job"
echo "results/fig_rate_vs_crb.png  sum rate and CRB satisfaction vs CRB threshold (also .pdf)"
