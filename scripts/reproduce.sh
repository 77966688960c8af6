#!/usr/bin/env bash
# The main job: reproduces Fig. 1 (a)-(c) of the paper. Installs what is
# missing, builds `isac` and its Python package (the figure scripts read
# results with it), runs the figure job files of one preset and draws
# the figures.
#
#   scripts/reproduce.sh           quick preset (minutes on 2 cores) -> results/
#   scripts/reproduce.sh paper     full-scale preset (hours)         -> results/paper/
#
# An interrupted run resumes where it stopped when started again; a job file
# edited since its results were written is run afresh.
set -euo pipefail
cd "$(dirname "$0")/.."

preset=${1:-quick}
case "$preset" in
  quick) out=results ;;
  paper) out=results/paper ;;
  *) echo "usage: scripts/reproduce.sh [quick|paper]" >&2; exit 2 ;;
esac

scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target isac isac_python

mkdir -p "$out"
python=/usr/bin/python3
figures=(fig_trajectories fig_rate_vs_crb fig_convergence)

run_figure() {  # job file -> results file, resuming a finished or interrupted one
  local job=$1 h5=$2
  if [[ -e $h5 ]]; then
    build/isac run "$job" -o "$h5" --resume && return 0
    echo "reproduce: $h5 does not match $job any more; running it afresh" >&2
  fi
  build/isac run "$job" -o "$h5" --force
}

for fig in "${figures[@]}"; do
  echo "== $fig ($preset preset: experiments/$preset/$fig.toml)" >&2
  run_figure "experiments/$preset/$fig.toml" "$out/$fig.h5"
  build/isac summary "$out/$fig.h5" > "$out/${fig}_summary.txt"
  build/isac export "$out/$fig.h5" --csv > "$out/$fig.csv"
done

"$python" scripts/plot_trajectories.py "$out/fig_trajectories.h5" "$out/fig_trajectories" \
  > "$out/fig_trajectories_distances.txt"
"$python" scripts/plot_rate_vs_crb.py "$out/fig_rate_vs_crb.h5" "$out/fig_rate_vs_crb" >/dev/null
"$python" scripts/plot_convergence.py "$out/fig_convergence.h5" "$out/fig_convergence" >/dev/null

echo
echo "Figures of the paper's Fig. 1 ($preset preset):"
echo "  $out/fig_trajectories.png   (a) UAV trajectories: straight line, DDPG and A2C flights (also .pdf)"
echo "  $out/fig_rate_vs_crb.png    (b) sum rate vs CRB threshold (also .pdf)"
echo "  $out/fig_convergence.png    (c) BCD objective vs iteration for three P_max (also .pdf)"
echo "Tables: $out/<figure>_summary.txt (mean and 95% CI per point), $out/<figure>.csv (one row"
echo "per job), $out/fig_trajectories_distances.txt; raw results: $out/<figure>.h5"
