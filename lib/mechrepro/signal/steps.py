"""Step inputs and step-response measures that are not tied to one physical model.

* :func:`step_input`, :func:`filtered_step_input`: test signals of time
  (a reference step, a load displacement that moves smoothly);
* :func:`step_metrics`: overshoot and settling time of a sampled response to
  a step applied at any time from any initial value;
* :func:`max_step_difference`, :func:`step_responses_agree`: how far two
  systems' step responses differ (e.g. a model and its approximation);
* :func:`max_bode_difference`: how far two systems' frequency responses differ.

What is a library call and what is written here: the measures of a step
response are python-control's :func:`control.step_info` (same overshoot and
settling conventions); :func:`step_metrics` only shifts the time and value
origin to the step, because ``step_info`` assumes a step at ``t = 0`` from
zero, treats a final value of 0 as "not given" and raises ``IndexError`` on a
response that never reaches 90 % of the step. Frequency and step responses
are :func:`control.frequency_response` and :func:`control.step_response`.
"""

from __future__ import annotations

import math

import control
import numpy as np

from ..validation import finite, positive, scalar_or_array

__all__ = [
    "filtered_step_input",
    "max_bode_difference",
    "max_step_difference",
    "step_input",
    "step_metrics",
    "step_figure_changes",
    "step_info_table",
    "step_responses_agree",
]


_SCALARS = frozenset((float, int, np.float64))


def _finite_scalars(*values) -> bool:
    """True if every value is a finite Python float or int (not a bool) or numpy float64: the scalar fast path."""
    for v in values:
        if type(v) not in _SCALARS or not math.isfinite(v):
            return False
    return True


def step_input(t, *, t0: float = 0.0, amplitude: float = 1.0):
    """A step of ``amplitude`` at time ``t0``: ``amplitude`` for ``t >= t0``, else 0.

    Parameters
    ----------
    t : array_like
        Time [s].
    t0 : float
        Time of the step [s].
    amplitude : float
        Height of the step (the unit of the signal, e.g. N for a force reference).

    Returns
    -------
    float or numpy.ndarray
        The signal at ``t``.

    Raises
    ------
    ValueError
        When ``t``, ``t0`` or ``amplitude`` is not finite.

    Examples
    --------
    >>> step_input([0.0, 2.0], t0=1.0, amplitude=2.5).tolist()
    [0.0, 2.5]
    """
    if _finite_scalars(t, t0, amplitude):  # the fast path of an ODE right-hand side: same value, no arrays
        return float(amplitude) if t >= t0 else 0.0
    t = finite("t", t)
    t0 = float(finite("t0", t0))
    amplitude = float(finite("amplitude", amplitude))
    return scalar_or_array(np.where(t >= t0, amplitude, 0.0))


def filtered_step_input(t, *, t0: float = 0.0, amplitude: float = 1.0, tau: float = 0.01):
    """A first-order filtered step ``amplitude (1 - exp(-(t - t0)/tau))`` for ``t >= t0``, else 0.

    Parameters
    ----------
    t : array_like
        Time [s].
    t0 : float
        Start of the step [s].
    amplitude : float
        Final value (the unit of the signal, e.g. m for a load displacement).
    tau : float
        Time constant of the first-order filter [s], > 0.

    Returns
    -------
    float or numpy.ndarray
        The signal at ``t``.

    Raises
    ------
    ValueError
        When ``t``, ``t0`` or ``amplitude`` is not finite, or ``tau`` is not positive.

    Examples
    --------
    One time constant after the start the signal is ``1 - 1/e`` of its final value:

    >>> round(float(filtered_step_input(1.5, t0=1.0, amplitude=2.0, tau=0.5)), 4)
    1.2642
    """
    if _finite_scalars(t, t0, amplitude, tau) and tau > 0:  # the fast path of an ODE right-hand side
        d = t - t0
        return float(amplitude) * (1.0 - math.exp(-(d if d > 0.0 else 0.0) / tau))
    t = finite("t", t)
    t0 = float(finite("t0", t0))
    amplitude = float(finite("amplitude", amplitude))
    tau = float(positive("tau", tau))
    return scalar_or_array(amplitude * (1.0 - np.exp(-np.maximum(t - t0, 0.0) / tau)))


def step_metrics(t, y, *, t0: float, final: float, initial: float | None = None, threshold: float = 0.01) -> dict:
    """Overshoot [%] and settling time [s after ``t0``] of a sampled step response.

    Parameters
    ----------
    t, y : array_like
        Time [s] and response samples (equal lengths).
    t0 : float
        Time of the step [s]; only samples at ``t >= t0`` are used.
    final : float
        Final (target) value of the response.
    initial : float, optional
        Value before the step (default: ``y`` at the first sample at or after ``t0``).
    threshold : float
        Settling band as a fraction of the step ``|final - initial|`` (0.01 for ``t_S1%``).

    Returns
    -------
    dict
        ``overshoot``: ``100 max(0, peak - final)/|final - initial|`` in the
        direction of the step [%]; ``settling_time``: the first time after
        which ``|y - final| < threshold |final - initial|`` for good, minus
        ``t0`` [s] (NaN if the response never settles within the samples).

    Raises
    ------
    ValueError
        For unequal lengths, ``t0`` after the last sample, ``final`` equal to
        the initial value, or a response that never reaches 90 % of the step
        (``control.step_info`` needs the rise).

    Notes
    -----
    The measures are :func:`control.step_info` applied to ``y - initial``
    over ``t - t0`` with ``yfinal = final - initial``; with ``initial = 0``
    and ``t0 = 0`` they are exactly ``step_info``'s ``Overshoot`` and
    ``SettlingTime``.

    Examples
    --------
    >>> tt = np.linspace(0, 5, 501)
    >>> step_metrics(tt, 1 - np.exp(-tt), t0=0.0, final=1.0)["overshoot"]
    0.0
    """
    t, y = finite("t", t).ravel(), finite("y", y).ravel()
    if t.shape != y.shape:
        raise ValueError(f"t and y must have the same length, got {t.size} and {y.size}")
    t0, final = float(finite("t0", t0)), float(finite("final", final))
    threshold = float(positive("threshold", threshold))
    sel = t >= t0
    if not np.any(sel):
        raise ValueError(f"t0={t0!r} is after the last sample ({t[-1]!r})")
    ts, ys = t[sel] - t0, y[sel]
    y_init = ys[0] if initial is None else float(finite("initial", initial))
    size = final - y_init
    if size == 0:
        raise ValueError(f"final={final!r} must differ from the initial value {y_init!r}")
    rel = ys - y_init
    if not np.any(np.sign(size) * (rel - 0.9 * size) >= 0):
        raise ValueError("the response never reaches 90 % of the step within the samples")
    info = control.step_info(rel, T=ts, yfinal=size, SettlingTimeThreshold=threshold)
    return {"overshoot": float(info["Overshoot"]), "settling_time": float(info["SettlingTime"])}


def max_step_difference(sys_a, sys_b, t) -> float:
    """Largest difference between the unit-step responses of two systems, as a fraction of ``sys_a``'s final value.

    Parameters
    ----------
    sys_a, sys_b : control.LTI
        Stable SISO systems (``sys_a`` with a non-zero DC gain).
    t : array_like
        Increasing sample times [s], starting at 0.

    Returns
    -------
    float
        ``max |y_a(t) - y_b(t)| / |y_a(inf)|`` [-].

    Raises
    ------
    ValueError
        When ``t`` is not finite, has fewer than two samples, does not increase or does not start at 0, or
        ``sys_a`` has a zero or infinite DC gain.

    Examples
    --------
    >>> g = control.tf([1.0], [1.0, 1.0])
    >>> round(max_step_difference(g, g * control.tf([1.0], [0.01, 1.0]), np.linspace(0, 5, 501)), 3)
    0.01
    """
    t = finite("t", t).ravel()
    if t.size < 2 or np.any(np.diff(t) <= 0) or t[0] != 0:
        raise ValueError("t must be increasing sample times starting at 0")
    final = float(np.real(control.dcgain(sys_a)))
    if final == 0 or not np.isfinite(final):
        raise ValueError(f"sys_a must have a finite, non-zero DC gain, got {final!r}")
    y_a = np.asarray(control.step_response(sys_a, T=t).outputs).ravel()
    y_b = np.asarray(control.step_response(sys_b, T=t).outputs).ravel()
    return float(np.max(np.abs(y_a - y_b)) / abs(final))


def step_responses_agree(sys_a, sys_b, *, t, threshold: float) -> bool:
    """Whether systems' unit-step responses differ by less than ``threshold`` of the final value.

    Parameters
    ----------
    sys_a, sys_b : control.LTI or sequence of control.LTI
        Stable SISO systems, or equally long sequences of them compared pairwise
        (all pairs must agree).
    t : array_like
        Sample times [s], from 0.
    threshold : float
        Largest difference that counts as "the same response", as a fraction of
        ``sys_a``'s final value [-], > 0.

    Returns
    -------
    bool
        ``max_step_difference(a, b, t) < threshold`` for every pair.

    Raises
    ------
    ValueError
        When ``threshold`` is not positive, the sequences differ in length, or a pair fails the checks of
        :func:`max_step_difference`.

    Examples
    --------
    >>> g = control.tf([1.0], [1.0, 1.0])
    >>> step_responses_agree(g, g, t=np.linspace(0, 5, 101), threshold=0.01)
    True
    """
    threshold = float(positive("threshold", threshold))
    pairs_a = list(sys_a) if isinstance(sys_a, (list, tuple)) else [sys_a]
    pairs_b = list(sys_b) if isinstance(sys_b, (list, tuple)) else [sys_b]
    if len(pairs_a) != len(pairs_b):
        raise ValueError(f"sys_a and sys_b must pair up, got {len(pairs_a)} and {len(pairs_b)} systems")
    return bool(all(max_step_difference(a, b, t) < threshold for a, b in zip(pairs_a, pairs_b, strict=True)))


def step_info_table(systems, *, t, threshold: float = 0.02):
    """``control.step_info`` of several systems as one table.

    Parameters
    ----------
    systems : mapping
        ``name -> control.LTI`` (SISO, stable).
    t : array_like
        Sample times of the step responses [s], from 0.
    threshold : float
        Settling band as a fraction of the final value (0.01 for ``t_S1%``).

    Returns
    -------
    pandas.DataFrame
        One row per system: ``Overshoot`` [%], ``SettlingTime`` [s], ``RiseTime``
        [s] (10-90 %) and ``Peak``.

    Raises
    ------
    ValueError
        When ``t`` is not finite or ``threshold`` is not positive.

    Examples
    --------
    >>> tab = step_info_table({"lag": control.tf([1.0], [0.05, 1.0])}, t=np.linspace(0, 1, 10001), threshold=0.01)
    >>> round(float(tab.loc["lag", "SettlingTime"]), 3)
    0.23
    """
    import pandas as pd

    t = finite("t", t).ravel()
    threshold = float(positive("threshold", threshold))
    rows = {name: control.step_info(sys, T=t, SettlingTimeThreshold=threshold) for name, sys in systems.items()}
    return pd.DataFrame(rows).T[["Overshoot", "SettlingTime", "RiseTime", "Peak"]]


def max_bode_difference(sys_a, sys_b, omega) -> tuple[float, float]:
    """Largest difference between two frequency responses: ``(max |dB_a - dB_b|, max |phase_a - phase_b|)``.

    Parameters
    ----------
    sys_a, sys_b : control.LTI
        SISO systems.
    omega : array_like
        Frequencies [rad/s], > 0.

    Returns
    -------
    (float, float)
        The largest magnitude difference [dB] and phase difference [deg] over ``omega``.

    Raises
    ------
    ValueError
        When an element of ``omega`` is not positive and finite.

    Notes
    -----
    The phase difference is ``angle(H_a/H_b)``, free of unwrapping ambiguity (it
    lies in [-180, 180] degrees).

    Examples
    --------
    >>> g = control.tf([1.0], [1.0, 1.0])
    >>> max_bode_difference(g, 2 * g, [0.1, 1.0])[1]
    0.0
    """
    w = positive("omega", omega).ravel()
    h_a = np.asarray(control.frequency_response(sys_a, w).complex).ravel()
    h_b = np.asarray(control.frequency_response(sys_b, w).complex).ravel()
    ratio = h_a / h_b
    return float(np.max(np.abs(20.0 * np.log10(np.abs(ratio))))), float(np.max(np.abs(np.degrees(np.angle(ratio)))))


def step_figure_changes(info, reference: str, modified: str, *, columns=("Overshoot", "SettlingTime")) -> dict:
    """Relative change of step-response figures between two rows of a :func:`step_info_table`.

    What "the time-domain specification is not affected" means for the figures
    a specification states (overshoot, settling time): each changes by
    ``|modified/reference - 1|``; a figure that is 0 in the reference (no
    overshoot) has changed by 0 if it stays 0, and by ``inf`` otherwise.

    Parameters
    ----------
    info : pandas.DataFrame
        A :func:`step_info_table`.
    reference, modified : str
        Its rows to compare.
    columns : sequence of str
        The figures.

    Returns
    -------
    dict
        ``column -> relative change`` [-].

    Raises
    ------
    ValueError
        If ``reference`` or ``modified`` is not a row of ``info``.

    Examples
    --------
    >>> import pandas as pd
    >>> info = pd.DataFrame({"Overshoot": [1.5, 2.25, 0.0, 0.0], "SettlingTime": [0.2, 0.1, 0.3, 0.33]},
    ...                     index=["a", "a2", "b", "b2"])
    >>> step_figure_changes(info, "a", "a2"), step_figure_changes(info, "b", "b2")["Overshoot"]
    ({'Overshoot': 0.5, 'SettlingTime': 0.5}, 0.0)
    """
    for row in (reference, modified):
        if row not in info.index:
            raise ValueError(f"no row {row!r} in the table; rows are {', '.join(map(str, info.index))}")
    out = {}
    for c in columns:
        r, m = float(info.loc[reference, c]), float(info.loc[modified, c])
        out[c] = abs(m / r - 1.0) if r != 0 else (0.0 if m == 0 else math.inf)
    return out
