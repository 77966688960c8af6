"""The statistics of ``isac summary`` (engine/io/results_statistics.cpp),
computed the same way, operation for operation, so that the numbers agree
to the last bit: Student's t by the series of Abramowitz & Stegun 26.7.3/4
and bisection, and sums taken in job order, shifted by the first value."""
import math

import numpy as np


def student_t_two_sided(t, dof):
    """P(|T| <= t) for Student's t with ``dof`` >= 1 degrees of freedom."""
    if dof < 1:
        raise ValueError(f"Student t needs dof >= 1, got {dof}")
    t = abs(t)
    if math.isinf(t):
        return 1.0
    theta = math.atan(t / math.sqrt(float(dof)))
    c2 = math.cos(theta) * math.cos(theta)
    term = total = 1.0
    if dof % 2 == 0:
        for k in range(1, (dof - 2) // 2 + 1):
            term *= (2.0 * k - 1.0) / (2.0 * k) * c2
            total += term
        return math.sin(theta) * total
    if dof == 1:
        return 2.0 * theta / math.pi
    for k in range(1, (dof - 3) // 2 + 1):
        term *= (2.0 * k) / (2.0 * k + 1.0) * c2
        total += term
    return 2.0 / math.pi * (theta + math.sin(theta) * math.cos(theta) * total)


def student_t_quantile(p, dof):
    """The t with P(T <= t) = p, for 0.5 <= p < 1."""
    if not 0.5 <= p < 1.0:
        raise ValueError(f"Student t quantile needs 0.5 <= p < 1, got {p}")
    target = 2.0 * p - 1.0
    lo, hi = 0.0, 1.0
    while student_t_two_sided(hi, dof) < target:
        lo, hi = hi, hi * 2.0
    i = 0
    while i < 200 and hi - lo > 1e-15 * hi:
        mid = 0.5 * (lo + hi)
        if student_t_two_sided(mid, dof) < target:
            lo = mid
        else:
            hi = mid
        i += 1
    return 0.5 * (lo + hi)


def _sequential_sum(values):
    # np.cumsum adds in order, one value after another, as the C++ loop does
    # (np.sum adds pairwise, which rounds differently).
    return float(np.cumsum(values)[-1]) if len(values) else 0.0


def mean_std_interval(values, t_quantile):
    """(mean, sample std, half-width) as mean_interval_with_t; NaN where
    undefined (mean for no values, the others for fewer than two)."""
    values = np.asarray(values, dtype=np.float64)
    n = len(values)
    if n == 0:
        return math.nan, math.nan, math.nan
    shift = values[0]
    mean_shifted = _sequential_sum(values - shift) / n
    mean = shift + mean_shifted
    if n < 2:
        return mean, math.nan, math.nan
    deviations = values - shift - mean_shifted
    squares = _sequential_sum(deviations * deviations)
    std = math.sqrt(squares / (n - 1.0))
    return mean, std, t_quantile * std / math.sqrt(n)


def mean_ci95(values):
    """(mean, 95 % Student-t half-width) of ``values`` as isac summary
    computes them; the half-width is 0 for fewer than two values, so that a
    single run draws without an error bar instead of failing."""
    n = len(values)
    t = student_t_quantile(0.975, n - 1) if n >= 2 else 0.0
    mean, _, half = mean_std_interval(values, t)
    return mean, (half if n >= 2 else 0.0)
