"""Propagation of printed-precision rounding of a paper's inputs.

A paper that prints its raw data rounded (say to 0.01 N) computed its
results from the unrounded values. A result recomputed from the printed data
can therefore differ from the printed result by as much as the rounding of
the inputs allows. This module bounds that difference, so a claim can be
judged against "what any data set consistent with the printed table could
give" rather than against an arbitrary tolerance.

The bound is the first-order worst case

    B = sum_i |f(x + h_i e_i) - f(x - h_i e_i)| / 2,

where ``h_i`` is half a unit of the last printed digit of input ``i``. For a
function that is linear in each input (means, ranges away from ties) the
central difference is the exact change, and for the quadratic forms of an
ANOVA the neglected second-order term is of order ``sum h_i^2``, far below
any printed digit. Written by hand: no library offers this small helper.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

__all__ = ["rounding_bound"]


def rounding_bound(
    func: Callable[[np.ndarray], float | np.ndarray],
    x: np.ndarray,
    half_unit: float | np.ndarray,
) -> np.ndarray:
    """Worst-case first-order change of ``func(x)`` when each ``x[i]`` is known only to ``±half_unit[i]``.

    Parameters
    ----------
    func : callable
        Maps an array shaped like ``x`` to a scalar or to an array of results
        (every statistic at once).
    x : array_like
        The inputs as printed.
    half_unit : float or array_like
        Half a unit of the last printed digit of each input (same unit as x;
        ``mechrepro.book.claims.parse_printed(text).half_unit`` gives it from the
        printed text).

    Returns
    -------
    numpy.ndarray
        The bound ``B`` for each output of ``func`` (same unit as that output).

    Raises
    ------
    ValueError
        If ``x`` is empty or not finite, or ``half_unit`` is negative or of
        another shape.

    Examples
    --------
    The mean of three inputs printed to 0.1 (half a unit 0.05) is known to ±0.05; their sum to ±0.15:

    >>> x = np.array([1.2, 3.4, 5.6])
    >>> [round(float(b), 12) for b in rounding_bound(lambda v: [v.mean(), v.sum()], x, 0.05)]
    [0.05, 0.15]
    """
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        raise ValueError("rounding_bound needs at least one input")
    if not np.all(np.isfinite(x)):
        raise ValueError("inputs must be finite")
    h = np.broadcast_to(np.asarray(half_unit, dtype=float), x.shape)
    if np.any(h < 0) or not np.all(np.isfinite(h)):
        raise ValueError("half_unit must be finite and non-negative")
    flat = x.ravel()
    hf = h.ravel()
    total = np.zeros_like(np.atleast_1d(np.asarray(func(x), dtype=float)))
    for i in range(flat.size):
        if hf[i] == 0:
            continue
        up = flat.copy()
        down = flat.copy()
        up[i] += hf[i]
        down[i] -= hf[i]
        f_up = np.atleast_1d(np.asarray(func(up.reshape(x.shape)), dtype=float))
        f_down = np.atleast_1d(np.asarray(func(down.reshape(x.shape)), dtype=float))
        total += np.abs(f_up - f_down) / 2.0
    return total
