"""isac.eval, isac.solve_sdpa and isac.solve_sdp: `isac eval` and `isac sdp`
in-process, on the same C++ code paths as the command line."""
import json
import operator
import os

# How in-memory inputs are named in messages.
EVAL_INPUT_NAME = "<dict>"
SDPA_TEXT_NAME = "<text>"


def _plain(value):
    """numpy arrays and scalars as the lists and numbers of JSON."""
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"{type(value).__name__} is not JSON serializable")


def evaluate(inputs):
    """The metrics of one slot from explicit inputs (docs/model.md §8): the
    dict that ``isac eval`` reads as JSON, numpy arrays accepted wherever it
    takes lists, and the dict it prints. Bad input raises
    isac.EvalInputError with the message of ``isac eval``, naming the input
    ``<dict>``."""
    from . import _core

    if isinstance(inputs, (str, bytes)):
        text = inputs.decode() if isinstance(inputs, bytes) else inputs
    else:
        # allow_nan=False: JSON has no NaN; the engine refuses it as JSON text would be.
        try:
            text = json.dumps(inputs, default=_plain, allow_nan=False)
        except ValueError as e:
            from ._errors import EvalInputError

            raise EvalInputError(f"{EVAL_INPUT_NAME}: {e}") from None
    return json.loads(_core.eval_json(text, EVAL_INPUT_NAME))


def solve_sdpa(problem, eps=1e-7, max_iters=100000, reduce=True):
    """Solves an SDPA sparse problem with the project's conic solver after
    its facial reduction presolve (``reduce=False``: ``--no-reduce``), as
    ``isac sdp --json``. ``problem`` is a path (str or os.PathLike) or the
    problem's text (a str holding a newline). Returns a dict: status,
    objective (inf for an infeasible, -inf for an unbounded problem),
    primal_objective, dual_objective, iterations, primal_residual,
    dual_residual, gap, setup_ms, solve_ms, reduced_constraints,
    combined_certificates, phase ("splitting" or "interior point"),
    interior_point_iterations, and the solution: x (numpy, size m), Y (the dual
    matrix, one numpy array per block: the diagonal of a diagonal block, the
    symmetric matrix of the others) and Z = sum F_i x_i - F_0 (the same
    layout). Where the presolve dropped a constraint k, x_k is 0 (its
    optimum is not attained) and Z is semidefinite only on the face the
    presolve restricted the block to. For an infeasible or unbounded
    problem, Y or x is the solver's certificate. A file that cannot be read
    raises isac.SdpaError with the message of ``isac sdp``."""
    from . import _core

    if isinstance(problem, os.PathLike) or (isinstance(problem, str) and "\n" not in problem):
        return _core.solve_sdpa_file(os.fspath(problem), eps, max_iters, reduce)
    if isinstance(problem, bytes):
        problem = problem.decode()
    return _core.solve_sdpa_text(problem, SDPA_TEXT_NAME, eps, max_iters, reduce)


# Entries below this fraction of a matrix's largest one may differ between
# (i, j) and (j, i): the rounding of a product such as B @ B.T.
SYMMETRY_TOLERANCE = 1e-12


def _coo(matrix, where):
    """(rows, cols, values, shape) of a dense array (1-D for a diagonal
    block) or of anything with scipy.sparse's ``tocoo()``, duplicates
    summed."""
    import numpy as np

    if hasattr(matrix, "tocoo"):
        coo = matrix.tocoo()
        shape = tuple(int(n) for n in coo.shape)
        try:
            rows = np.asarray(coo.row, dtype=np.int64).ravel()
            cols = np.asarray(coo.col, dtype=np.int64).ravel()
            values = np.asarray(coo.data, dtype=float).ravel()
        except (TypeError, ValueError):
            raise ValueError(f"{where}: the sparse matrix does not hold real numbers") from None
        if len(shape) != 2 or not len(rows) == len(cols) == len(values):
            raise ValueError(f"{where}: tocoo() gave no consistent row, col and data")
        if len(rows) and (rows.min() < 0 or cols.min() < 0 or rows.max() >= shape[0]
                          or cols.max() >= shape[1]):
            raise ValueError(f"{where}: a sparse entry lies outside its shape {shape}")
        if len(rows):
            key = rows * shape[1] + cols
            unique, inverse = np.unique(key, return_inverse=True)
            values = np.bincount(inverse, weights=values, minlength=len(unique))
            rows, cols = unique // shape[1], unique % shape[1]
        return rows, cols, values, shape
    try:
        dense = np.asarray(matrix, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{where}: not a matrix of real numbers") from None
    if dense.ndim == 1:
        rows = np.flatnonzero(dense)
        return rows, rows.copy(), dense[rows], dense.shape
    if dense.ndim != 2:
        raise ValueError(f"{where}: expected a 1-D (diagonal block) or 2-D array, got "
                         f"{dense.ndim}-D")
    rows, cols = np.nonzero(dense)
    return rows, cols, dense[rows, cols], dense.shape


def _block_entries(matrix, size, where):
    """The upper-triangle entries (rows, cols, values) of one block of SDPA
    size ``size`` (negative: diagonal), after checking its shape and
    symmetry."""
    import numpy as np

    rows, cols, values, shape = _coo(matrix, where)
    if not np.isfinite(values).all():
        raise ValueError(f"{where}: holds a NaN or an infinity")
    n = abs(size)
    if len(shape) == 1:
        if size > 0:
            raise ValueError(f"{where}: a 1-D array is a diagonal block, but block has "
                             f"order {n} and is not diagonal")
        if shape[0] != n:
            raise ValueError(f"{where}: expected {n} diagonal entries, got {shape[0]}")
        return rows, cols, values
    if shape != (n, n):
        raise ValueError(f"{where}: expected shape ({n}, {n}), got {shape}")
    if size < 0 and (rows != cols).any():
        raise ValueError(f"{where}: off-diagonal entries in a diagonal block")
    if len(values):
        # The transpose's value at each entry's position (0 where it has none).
        key = rows * n + cols
        order = np.argsort(key)
        sorted_key = key[order]
        mirror = cols * n + rows
        at = np.minimum(np.searchsorted(sorted_key, mirror), len(key) - 1)
        transposed = np.where(sorted_key[at] == mirror, values[order][at], 0.0)
        asymmetry = np.abs(values - transposed).max()
        if asymmetry > SYMMETRY_TOLERANCE * np.abs(values).max():
            raise ValueError(f"{where}: not symmetric (|F - F'| up to {asymmetry:.3g})")
    upper = rows <= cols
    return rows[upper], cols[upper], values[upper]


def _block_sizes(F, blocks):
    """The SDPA block sizes: ``blocks`` checked, or read off the first matrix
    given for each block."""
    import numpy as np

    nblocks = len(F[0])
    if blocks is not None:
        try:
            sizes = [operator.index(n) for n in blocks]
        except TypeError:
            sizes = []
        if len(sizes) != nblocks or any(n == 0 for n in sizes):
            raise ValueError(f"blocks: expected {nblocks} nonzero block sizes (negative for "
                             f"a diagonal block), got {list(blocks)}")
        return sizes
    sizes = []
    for b in range(nblocks):
        given = next((Fi[b] for Fi in F if Fi[b] is not None), None)
        if given is None:
            raise ValueError(f"F[*][{b}]: every matrix of block {b} is None; pass blocks= "
                             "to give its size")
        shape = given.shape if hasattr(given, "tocoo") else np.shape(given)
        if len(shape) not in (1, 2):
            raise ValueError(f"F[*][{b}]: expected 1-D or 2-D arrays, got shape {shape}")
        sizes.append(-shape[0] if len(shape) == 1 else shape[0])
    return sizes


def solve_sdp(c, F, blocks=None, eps=1e-7, max_iters=100000, reduce=True):
    """Solves the SDPA problem min c'x s.t. sum_i F_i x_i - F_0 psd (dual
    max tr(F_0 Y) s.t. tr(F_i Y) = c_i, Y psd) given as arrays, as
    solve_sdpa solves its file. ``c``: m numbers. ``F``: m + 1 entries
    F_0..F_m, each a list of the blocks' matrices (or a single matrix for a
    problem of one block): dense numpy arrays, scipy.sparse matrices (or
    anything with ``tocoo()``), a 1-D array for a diagonal block, None for a
    zero block. ``blocks``: the SDPA block sizes (negative for diagonal
    blocks), needed only for a block that is None in every F_i. Returns the
    dict of solve_sdpa. Bad shapes, asymmetric or non-finite matrices raise
    ValueError naming the matrix (``F[i][b]``)."""
    import numpy as np

    from . import _core

    try:
        c = np.asarray(c, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("c: not a vector of real numbers") from None
    if c.ndim != 1 or len(c) < 1:
        raise ValueError(f"c: expected a vector of m >= 1 numbers, got shape {c.shape}")
    if not np.isfinite(c).all():
        raise ValueError("c: holds a NaN or an infinity")
    m = len(c)
    if not isinstance(F, (list, tuple)):
        raise ValueError(f"F: expected a list of the m + 1 = {m + 1} matrices F_0..F_{m}, got "
                         f"{type(F).__name__}")
    if len(F) != m + 1:
        raise ValueError(f"F: expected m + 1 = {m + 1} entries F_0..F_{m} for the {m} "
                         f"numbers of c, got {len(F)}")
    F = [list(Fi) if isinstance(Fi, (list, tuple)) else [Fi] for Fi in F]
    for i, Fi in enumerate(F):
        if len(Fi) != len(F[0]):
            raise ValueError(f"F[{i}]: has {len(Fi)} blocks, F[0] has {len(F[0])}")
    if not F[0]:
        raise ValueError("F[0]: expected at least one block")
    sizes = _block_sizes(F, blocks)
    parts = []
    for i, Fi in enumerate(F):
        for b, matrix in enumerate(Fi):
            if matrix is None:
                continue
            rows, cols, values = _block_entries(matrix, sizes[b], f"F[{i}][{b}]")
            keep = values != 0.0
            count = int(keep.sum())
            parts.append((np.full(count, i), np.full(count, b), rows[keep], cols[keep],
                          values[keep]))
    if parts:
        matrix, block, row, col, value = (np.concatenate(p) for p in zip(*parts))
    else:
        matrix = block = row = col = np.zeros(0, dtype=np.int64)
        value = np.zeros(0)
    return _core.solve_sdpa_arrays(c, np.asarray(sizes), matrix, block, row, col, value, eps,
                                   max_iters, reduce)
