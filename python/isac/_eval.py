"""isac.eval and isac.solve_sdpa: `isac eval` and `isac sdp` in-process, on
the same C++ code paths as the command line."""
import json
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
    combined_certificates. A file that cannot be read raises
    isac.SdpaError with the message of ``isac sdp``."""
    from . import _core

    if isinstance(problem, os.PathLike) or (isinstance(problem, str) and "\n" not in problem):
        return _core.solve_sdpa_file(os.fspath(problem), eps, max_iters, reduce)
    if isinstance(problem, bytes):
        problem = problem.decode()
    return _core.solve_sdpa_text(problem, SDPA_TEXT_NAME, eps, max_iters, reduce)
