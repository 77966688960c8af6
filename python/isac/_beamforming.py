"""isac.beamforming: bfwot's beamforming on a trajectory of the caller's,
scored by the engine as every job is (engine/algorithms/bfwot.hpp)."""
import os

from ._errors import InputError
from ._toml import job_toml

# How params given as a dict are named in messages.
DICT_PARAMS_NAME = "<dict>"


def beamforming(params, trajectory, realization=0):
    """The FP beamforming of ``bfwot`` for ``trajectory`` (U, N+1, 3) in
    metres, on realization ``realization`` of ``params`` (a dict of job-file
    keys, one value each, or a job-file path): the users, targets and fading
    that ``isac run`` draws for realization r from the params' seed. Returns
    the metrics under the results file's names (sum_rate, ...,
    learned_sum_rate; status as text; slot_rates, slot_crbs,
    energy_per_uav, trajectory, users, targets, history as numpy arrays),
    the beams (user_beams (N, M, V) complex, sensing_covariances
    (N, K, M, M) complex), slot_powers (N, U) in W and the owner UAV of each
    user and target (user_uav, target_uav).

    A params dict or file the engine refuses, or one that sweeps a key,
    raises isac.JobFileError; a trajectory of the wrong shape or with
    positions that are not finite or not above the ground raises
    isac.InputError (a ValueError)."""
    import numpy as np

    from . import _core

    if isinstance(params, dict):
        where, text = DICT_PARAMS_NAME, job_toml(params)
    elif isinstance(params, (str, os.PathLike)):
        where = os.fspath(params)
        try:
            with open(where, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise InputError(f"{where}: cannot read the job file: {e.strerror}") from None
    else:
        raise TypeError(f"params must be a dict or a job-file path, got {type(params).__name__}")
    if isinstance(realization, bool) or not isinstance(realization, (int, np.integer)):
        raise InputError(f"realization must be an integer, got {realization!r}")
    try:
        xyz = np.asarray(trajectory, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError("trajectory must be a numeric array of shape (U, N+1, 3)") from None
    if xyz.ndim != 3 or xyz.shape[2] != 3:
        raise InputError(f"trajectory has shape {xyz.shape}; it must be (U, N+1, 3)")
    return _core.beamforming(text, where, np.ascontiguousarray(xyz), int(realization))
