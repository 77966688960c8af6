"""Exit 0 when two isac results files hold the same datasets, byte for byte,
outside /timing and /provenance (which differ between runs of one sweep);
otherwise print the first difference and exit 1.

    /usr/bin/python3 tests/scripts/same_results.py A.h5 B.h5
"""
import sys

import h5py
import numpy as np

SKIPPED = ("timing/", "provenance/")


def datasets(f):
    names = []
    f.visititems(lambda name, obj: names.append(name) if isinstance(obj, h5py.Dataset) else None)
    return sorted(n for n in names if not n.startswith(SKIPPED))


def same(x, y):
    if not isinstance(x, np.ndarray):
        return x == y  # a scalar string
    if x.dtype.kind == "O":  # variable-length strings
        return x.shape == y.shape and all(p == q for p, q in zip(x.ravel(), y.ravel()))
    return x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes()


def main(a, b):
    with h5py.File(a, "r", locking=False) as fa, h5py.File(b, "r", locking=False) as fb:
        na, nb = datasets(fa), datasets(fb)
        if na != nb:
            print(f"different datasets: {sorted(set(na) ^ set(nb))}")
            return 1
        for name in na:
            if not same(fa[name][()], fb[name][()]):
                print(f"/{name} differs")
                return 1
    print(f"{len(na)} datasets equal")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
