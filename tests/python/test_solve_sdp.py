"""isac.solve_sdp and the solution of isac.solve_sdpa: closed forms, an LP,
SDPLIB problems as arrays, the optimality conditions, bad input."""
import numpy as np
import pytest

import isac
from conftest import ROOT

SDPLIB = ROOT / "data" / "sdplib"


class Coo:
    """Only the scipy.sparse interface solve_sdp reads (scipy is optional)."""

    def __init__(self, dense):
        dense = np.asarray(dense, dtype=float)
        self.shape = dense.shape
        self.row, self.col = np.nonzero(dense)
        self.data = dense[self.row, self.col]

    def tocoo(self):
        return self


def read_sdpa(path):
    """c and F[i][b] (dense; 1-D for diagonal blocks) of an SDPA sparse file."""
    lines = [line.replace(",", " ").replace("{", " ").replace("}", " ").split()
             for line in path.read_text().splitlines()]
    lines = [w for w in lines if w and w[0][0] not in "\"*"]
    m, nblocks = int(lines[0][0]), int(lines[1][0])
    sizes = [int(n) for n in lines[2][:nblocks]]
    c = np.array([float(v) for v in lines[3][:m]])
    F = [[np.zeros(-n) if n < 0 else np.zeros((n, n)) for n in sizes] for _ in range(m + 1)]
    for words in lines[4:]:
        i, b, r, j = (int(w) for w in words[:4])
        block = F[i][b - 1]
        if block.ndim == 1:
            block[r - 1] = float(words[4])
        else:
            block[r - 1, j - 1] = block[j - 1, r - 1] = float(words[4])
    return c, F, sizes


def check_optimality(c, F, sizes, got, tol, whole_blocks=True):
    """Y psd with tr(F_i Y) = c_i, Z = sum F_i x_i - F_0 psd, tr(Z Y) = 0, and
    the returned Z is the one at the returned x. Without whole_blocks (a
    constraint dropped by the presolve, x_k = 0) Z is psd only on the face,
    and only Y is checked."""
    x, Y, Z = got["x"], got["Y"], got["Z"]
    assert x.shape == (len(c),) and len(Y) == len(Z) == len(sizes)

    def full(v, n):
        return np.diag(v) if n < 0 else v

    scale = 1.0 + max(np.abs(full(Fib, n)).max() for Fi in F for Fib, n in zip(Fi, sizes))
    for b, n in enumerate(sizes):
        assert Y[b].shape == Z[b].shape == ((-n,) if n < 0 else (n, n))
        zb = sum(x[i - 1] * full(F[i][b], n) for i in range(1, len(F))) - full(F[0][b], n)
        assert np.allclose(full(Z[b], n), zb, atol=1e-12 * scale * (1 + np.abs(x).max()))
        for M in (full(Y[b], n), full(Z[b], n))[:2 if whole_blocks else 1]:
            assert np.allclose(M, M.T)
            assert np.linalg.eigvalsh(M).min() > -tol * (1 + np.abs(M).max())
    traces = [sum(np.sum(full(F[i][b], n) * full(Y[b], n)) for b, n in enumerate(sizes))
              for i in range(1, len(F))]
    assert np.allclose(traces, c, atol=tol * (1 + np.abs(c).max()))
    if whole_blocks:
        gap = sum(np.sum(full(Z[b], n) * full(Y[b], n)) for b, n in enumerate(sizes))
        assert abs(gap) < tol * (1 + abs(got["objective"]))


def test_smallest_eigenvalue_in_closed_form():
    # max tr(-C Y) s.t. tr(Y) = 1, Y psd is -lambda_min(C) at Y = v v'; the
    # primal min x s.t. x I + C psd has x = -lambda_min(C).
    rng = np.random.default_rng(7)
    B = rng.standard_normal((6, 6))
    C = B + B.T
    values, vectors = np.linalg.eigh(C)
    got = isac.solve_sdp([1.0], [[-C], [np.eye(6)]], eps=1e-9)
    assert got["status"] == "solved"
    assert got["objective"] == pytest.approx(-values[0], abs=1e-6)
    assert got["x"] == pytest.approx([-values[0]], abs=1e-6)
    v = vectors[:, 0]
    assert np.abs(got["Y"][0] - np.outer(v, v)).max() < 1e-5
    assert np.abs(got["Z"][0] - (C - values[0] * np.eye(6))).max() < 1e-5
    check_optimality(np.ones(1), [[-C], [np.eye(6)]], [6], got, 1e-6)
    # The same problem as sparse matrices (a single block needs no list).
    sparse = isac.solve_sdp(np.ones(1), [Coo(-C), Coo(np.eye(6))], eps=1e-9)
    assert sparse["x"] == pytest.approx(got["x"], abs=1e-9)


def test_a_complex_hermitian_block_comes_back_real():
    # The real embedding [[A, -B], [B, A]] of a Hermitian C = A + iB: the
    # solver takes the block as a Hermitian one of half the order; the
    # optimum is still -lambda_min(C), each eigenvalue of C twice in the
    # embedding, so only the optimality conditions pin Y down.
    rng = np.random.default_rng(11)
    H = rng.standard_normal((3, 3)) + 1j * rng.standard_normal((3, 3))
    H = H + H.conj().T
    C = np.block([[H.real, -H.imag], [H.imag, H.real]])
    got = isac.solve_sdp([1.0], [[-C], [np.eye(6)]], eps=1e-9)
    assert got["status"] == "solved"
    assert got["objective"] == pytest.approx(-np.linalg.eigvalsh(H)[0], abs=1e-6)
    check_optimality(np.ones(1), [[-C], [np.eye(6)]], [6], got, 1e-6)


def test_lp_with_diagonal_blocks():
    # min 2 x1 + 3 x2 s.t. x >= 0, x1 + x2 >= 1: x = (1, 0); its dual
    # y1 + y3 = 2, y2 + y3 = 3, max y3 has Y = (0, 1 | 2).
    c = np.array([2.0, 3.0])
    F = [[None, np.array([1.0])],
         [np.array([1.0, 0.0]), np.array([1.0])],
         [np.array([0.0, 1.0]), np.array([1.0])]]
    got = isac.solve_sdp(c, F, eps=1e-9)
    assert got["status"] == "solved"
    assert got["objective"] == pytest.approx(2.0, abs=1e-7)
    assert got["x"] == pytest.approx([1.0, 0.0], abs=1e-7)
    assert [y.shape for y in got["Y"]] == [(2,), (1,)]
    assert np.concatenate(got["Y"]) == pytest.approx([0.0, 1.0, 2.0], abs=1e-7)
    assert np.concatenate(got["Z"]) == pytest.approx([1.0, 0.0, 0.0], abs=1e-7)
    F[0][0] = np.zeros(2)
    check_optimality(c, F, [-2, -1], got, 1e-7)


# gpp100's tr(J Y) = 0 is dropped by the presolve.
@pytest.mark.parametrize("name", ["truss1", "qap5", "gpp100"])
def test_sdplib_arrays_solve_as_the_file(name):
    path = SDPLIB / f"{name}.dat-s"
    c, F, sizes = read_sdpa(path)
    from_file = isac.solve_sdpa(path)
    got = isac.solve_sdp(c, F)
    assert got["status"] == from_file["status"] == "solved"
    assert got["objective"] == pytest.approx(from_file["objective"], rel=1e-9)
    assert np.abs(got["x"] - from_file["x"]).max() <= 1e-8 * (1 + np.abs(got["x"]).max())
    assert got["iterations"] == from_file["iterations"]
    check_optimality(c, F, sizes, got, 1e-5, whole_blocks=got["reduced_constraints"] == 0)


def test_a_dropped_constraint_has_x_zero_and_a_feasible_Y():
    # tr(J Y) = 0 with J = 11' forces Y1 = 0: the presolve drops x_2 (its
    # optimum runs off to infinity) and solves on the face 1' perp, where the
    # optimum is the smallest eigenvalue of C there.
    rng = np.random.default_rng(3)
    B = rng.standard_normal((5, 5))
    C = B + B.T
    J = np.ones((5, 5))
    got = isac.solve_sdp([1.0, 0.0], [[-C], [np.eye(5)], [J]], eps=1e-9)
    assert got["status"] == "solved" and got["reduced_constraints"] == 1
    V = np.linalg.svd(np.ones((1, 5)))[2][1:].T  # orthonormal basis of 1' perp
    smallest = np.linalg.eigvalsh(V.T @ C @ V)[0]
    assert got["objective"] == pytest.approx(-smallest, abs=1e-6)
    assert got["x"] == pytest.approx([-smallest, 0.0], abs=1e-6)
    Y = got["Y"][0]
    assert np.trace(Y) == pytest.approx(1.0, abs=1e-7)
    assert abs(np.sum(J * Y)) < 1e-9
    assert np.linalg.eigvalsh(Y).min() > -1e-7
    assert np.linalg.eigvalsh(V.T @ got["Z"][0] @ V).min() > -1e-6


def test_solve_sdpa_returns_the_solution_with_the_summary():
    path = SDPLIB / "truss1.dat-s"
    got = isac.solve_sdpa(path)
    c, F, sizes = read_sdpa(path)
    assert c @ got["x"] == pytest.approx(got["primal_objective"], rel=1e-9)
    dual = sum(np.sum(F[0][b] * got["Y"][b]) for b in range(len(sizes)))
    assert dual == pytest.approx(got["dual_objective"], rel=1e-9)


@pytest.mark.parametrize("c, F, blocks, message", [
    ([1.0], [[np.eye(2)]], None, r"F: expected m \+ 1 = 2"),
    ([[1.0]], [[np.eye(2)], [np.eye(2)]], None, r"c: expected a vector"),
    ([np.nan], [[np.eye(2)], [np.eye(2)]], None, r"c: holds a NaN"),
    ([1.0], np.zeros((2, 2, 2)), None, r"F: expected a list"),
    ([1.0], [[np.eye(2)], [np.eye(3)]], None, r"F\[1\]\[0\]: expected shape \(2, 2\)"),
    ([1.0], [[np.eye(2)], [np.eye(2), np.eye(2)]], None, r"F\[1\]: has 2 blocks"),
    ([1.0], [[np.eye(2)], [np.array([[1.0, 2.0], [0.0, 1.0]])]], None,
     r"F\[1\]\[0\]: not symmetric"),
    ([1.0], [[np.eye(2)], [np.array([[1.0, np.inf], [np.inf, 1.0]])]], None,
     r"F\[1\]\[0\]: holds a NaN"),
    ([1.0], [[np.eye(2)], [np.ones(2)]], [2], r"F\[1\]\[0\]: a 1-D array is a diagonal block"),
    ([1.0], [[np.ones(2)], [np.ones(3)]], None, r"F\[1\]\[0\]: expected 2 diagonal entries"),
    ([1.0], [[np.eye(2)], [np.ones((2, 2))]], [-2], r"F\[1\]\[0\]: off-diagonal entries"),
    ([1.0], [[None], [None]], None, r"every matrix of block 0 is None"),
    ([1.0], [[np.eye(2)], [np.eye(2)]], [2, 3], r"blocks: expected 1 nonzero"),
    ([1.0], [[np.eye(2)], [np.eye(2)]], [2.5], r"blocks: expected 1 nonzero"),
    ([1.0], [[np.eye(2)], [np.zeros((2, 2, 2))]], None, r"F\[1\]\[0\]: expected a 1-D"),
    ([1.0], [[np.eye(2)], [[["a", "b"], ["c", "d"]]]], None, r"F\[1\]\[0\]: not a matrix"),
])
def test_bad_input_raises_value_error_naming_it(c, F, blocks, message):
    with pytest.raises(ValueError, match=message):
        isac.solve_sdp(c, F, blocks=blocks)


def test_bad_settings_raise_the_cli_message():
    with pytest.raises(isac.InputError, match="--eps"):
        isac.solve_sdp([1.0], [[np.eye(2)], [np.eye(2)]], eps=-1.0)
