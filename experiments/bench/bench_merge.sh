#!/usr/bin/env bash
# The shard merge benchmark of docs/performance.md ("Shard merge"): the
# 100k-job `fixed` sweep (experiments/bench/sweep_100k.toml) as N shards
# (default 100), then
#   1. `isac merge` of the N shard files: wall time and peak memory,
#   2. its peer in the same run: `cat` of the same shard bytes into one file
#      (the copy's I/O floor),
#   3. the alternative to a copy: an HDF5 virtual-dataset file over the shards
#      (made by h5py), its creation time, and a full read of two datasets
#      through it against the same read from the merged file.
#   experiments/bench/bench_merge.sh [N] [DIR]      from the repository root
# Shard files already complete in DIR are kept (remove DIR to start over).
set -euo pipefail
cd "$(dirname "$0")/../.."
n=${1:-100}
dir=${2:-/tmp/isac-bench-merge}
job=experiments/bench/sweep_100k.toml
isac=${ISAC:-build/isac}
mkdir -p "$dir"
timed() { /usr/bin/time -f "%e s wall, %U s user, %S s sys, peak RSS %M KB" "$@"; }

shards=()
start=$SECONDS
for ((i = 0; i < n; i++)); do
  f=$dir/shard_$i.h5
  shards+=("$f")
  if [ -e "$f" ]; then
    "$isac" run "$job" -o "$f" --shard "$i/$n" --resume --quiet --threads 2
  else
    "$isac" run "$job" -o "$f" --shard "$i/$n" --quiet --threads 2
  fi
done
echo "shards: $n files made in $((SECONDS - start)) s; sizes:"
du -cb "${shards[@]}" | tail -n 1 | awk '{printf "  total %.1f MiB\n", $1 / 1048576}'
ls -l "${shards[0]}" | awk '{printf "  one shard %.1f MiB\n", $5 / 1048576}'

sync
echo "1. isac merge ($n shards -> merged.h5):"
timed "$isac" merge "$dir/merged.h5" "${shards[@]}" --force --quiet
ls -l "$dir/merged.h5" | awk '{printf "  merged file %.1f MiB\n", $5 / 1048576}'
echo "2. peer: cat of the same shard bytes into one file:"
timed cat "${shards[@]}" >"$dir/concatenated.bin"
rm -f "$dir/concatenated.bin"

echo "3. virtual datasets over the shards (h5py):"
/usr/bin/python3 - "$dir" "${shards[@]}" <<'PY'
import sys, time, h5py, numpy as np

out_dir, shards = sys.argv[1], sys.argv[2:]
t0 = time.perf_counter()
with h5py.File(shards[0], "r", locking=False) as first:
    J = int(first.attrs["job_count"])
    ranges = []
    for s in shards:
        with h5py.File(s, "r", locking=False) as f:
            ranges.append((s, int(f.attrs["shard_job_begin"]), int(f.attrs["shard_job_end"])))
    with h5py.File(f"{out_dir}/virtual.h5", "w") as v:
        for k, val in first.attrs.items():
            v.attrs[k] = val
        per_job = []
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and (name.startswith("results/") or name.startswith("timing/")) \
               and not name.endswith(("_offset", "_shape")):
                per_job.append(name)
            elif isinstance(obj, h5py.Dataset) and not name.startswith("provenance/"):
                first.copy(first[name], v, name)  # manifest and index tables: one copy
        first.visititems(visit)
        for name in per_job:
            d = first[name]
            layout = h5py.VirtualLayout(shape=d.shape, dtype=d.dtype)
            off = None
            base = name.split("/")[-1]
            if d.shape[0] != J:  # a flat per-job array: map through its offsets
                off = first[f"results/{base}_offset"][()]
            for s, b, e in ranges:
                lo, hi = (b, e) if off is None else (int(off[b]), int(off[e]))
                if hi > lo:
                    layout[lo:hi] = h5py.VirtualSource(s, name, shape=d.shape)[lo:hi]
            v.create_virtual_dataset(name, layout, fillvalue=0)
t1 = time.perf_counter()
print(f"  virtual file made in {t1 - t0:.2f} s")

def read_all(path):
    t = time.perf_counter()
    with h5py.File(path, "r", locking=False) as f:
        rate = f["results/sum_rate"][()]
        traj = f["results/trajectory"][()]
    return time.perf_counter() - t, rate, traj

tv, rv, xv = read_all(f"{out_dir}/virtual.h5")
tm, rm, xm = read_all(f"{out_dir}/merged.h5")
assert rv.tobytes() == rm.tobytes() and xv.tobytes() == xm.tobytes(), "virtual and merged differ"
print(f"  full read of sum_rate + trajectory: virtual {tv:.2f} s, merged {tm:.2f} s "
      f"({tv / tm:.2f}x), same bytes")
PY
