"""The compiled right-hand side of :func:`mechrepro.hydraulics.simulate` (numba, cached on disk).

The same arithmetic as Eqs. (1)-(9) written out in :func:`~mechrepro.hydraulics.simulate`'s notes: the
servovalve (Eq. 1), the orifice flows with leakage (Eqs. 2-5, signed square roots), chamber continuity with the
pressure floor (Eqs. 6-7), Newton's law of the rod (Eq. 8) and the load cell (Eq. 9), with the controller and
prefilter as state-space blocks. The time signals (reference, load displacement, open-loop command) are either one
of :mod:`mechrepro.signal.steps`' steps, described in ``sig`` and evaluated here with the same arithmetic, or
any callable, evaluated by the caller and passed as a number. Kernels live at module level so that
numba's on-disk cache keys them by name (see :mod:`mechrepro._rotor_kernels`).

Packed inputs
    ``prm``: ``p_s, p_t, beta_e, A_u, M, K_vp, K_vinp, U_n, omega_nv^2, 2 xi_v omega_nv, K_S, f_v, f_c, v_c,
    V_0, V_floor, p_min, p_band, u_max, anti_windup, D_c, D_f, has_controller, has_prefilter`` (SI units);
    ``mc``: the controller's ``A`` (``nc`` rows), then its ``B`` and ``C`` rows; ``mf``: the prefilter's, likewise;
    ``sig``: one row per signal (reference, load displacement, open-loop command), ``kind, t0, amplitude, tau``:
    kind 0 a constant ``amplitude``, 1 :func:`~mechrepro.signal.step_input`, 2
    :func:`~mechrepro.signal.filtered_step_input`, 3 the value the caller passes.

Examples
--------
>>> import numpy as np
>>> round(ssqrt(-4.0), 1), valve_flows(0.0, 2e6, 2e6, 4e6, 0.0, 1e-7, 0.0, 10.0)
(-2.0, (0.0, 0.0))
>>> signal(np.array([1.0, 2.0, 4e3, 0.0]), 2.5, 0.0)   # a 4 kN step at 2 s
4000.0
"""

import math

import numpy as np
from numba import njit

__all__ = ["commands", "rhs", "signal", "ssqrt", "valve_flows"]


@njit(cache=True)
def ssqrt(x):
    """Signed square root."""
    return math.sqrt(x) if x >= 0 else -math.sqrt(-x)


@njit(cache=True)
def valve_flows(u, pa, pb, p_s, p_t, k_vp, k_vinp, u_n):
    """Eqs. (2)-(5) at one point, no checks (the convention of ``valve_flows``): ``(q_vA, q_vB)`` [m^3/s]."""
    opening = k_vp * abs(u) / u_n + k_vinp
    if u >= 0:
        return (opening * ssqrt(p_s - pa) - k_vinp * ssqrt(pa - p_t),
                opening * ssqrt(pb - p_t) - k_vinp * ssqrt(p_s - pb))
    return (-opening * ssqrt(pa - p_t) + k_vinp * ssqrt(p_s - pa),
            -opening * ssqrt(p_s - pb) + k_vinp * ssqrt(pb - p_t))


@njit(cache=True)
def signal(row, t, given):
    """Signal ``row`` of ``sig`` at time ``t`` [s] (``given``: its value when the caller evaluates it)."""
    kind, t0, amplitude = row[0], row[1], row[2]
    if kind == 0.0:
        return amplitude
    if kind == 1.0:
        return amplitude if t >= t0 else 0.0
    if kind == 2.0:
        d = t - t0
        return amplitude * (1.0 - math.exp(-(d if d > 0.0 else 0.0) / row[3]))
    return given


@njit(cache=True)
def _floor(pr, dpdt, p_min, p_band):
    """The pressure floor: a negative rate scaled smoothly to zero over ``p_band`` above ``p_min``."""
    if dpdt >= 0.0 or pr >= p_min + p_band:
        return dpdt
    if pr <= p_min:
        return 0.0
    s = (pr - p_min) / p_band
    return dpdt * s * s * (3.0 - 2.0 * s)


@njit(cache=True)
def _dot(row, y, start):
    """``row @ y[start:start + len(row)]``, through BLAS as numpy does (the same rounding)."""
    if row.size == 0:
        return 0.0
    return np.dot(row, y[start:start + row.size])


@njit(cache=True)
def _matvec(mat, y, start):
    """``mat @ y[start:start + n]`` for a square ``mat``, through BLAS as numpy does (the same rounding)."""
    if mat.shape[0] == 0:
        return np.zeros(0)
    return np.dot(mat, y[start:start + mat.shape[1]])


@njit(cache=True)
def _command(y, r, xl, u_open, prm, mc, mf):
    """Saturated ``U_C``, its unsaturated value and the controller error ``e`` at state ``y``."""
    u_max = prm[18]
    if prm[22] == 0.0:
        u = u_open
        e = 0.0
    else:
        nc, nf = mc.shape[1], mf.shape[1]
        if prm[23] != 0.0:
            r = _dot(mf[nf + 1], y, 6 + nc) + prm[21] * r
        e = r - prm[10] * (y[4] - xl)
        u = _dot(mc[nc + 1], y, 6) + prm[20] * e
    uc = -u_max if -u_max > u else u  # min(max(u, -u_max), u_max), as Python orders it
    uc = u_max if u_max < uc else uc
    return uc, u, e


@njit(cache=True)
def rhs(t, y, given, prm, mc, mf, sig):
    """The state derivative at time ``t`` [s] and state ``y``; ``given``: the signals the caller evaluated."""
    r, xl = signal(sig[0], t, given[0]), signal(sig[1], t, given[1])
    u_open = signal(sig[2], t, given[2]) if prm[22] == 0.0 else 0.0
    p_s, p_t, beta, a, m = prm[0], prm[1], prm[2], prm[3], prm[4]
    k_vp, k_vinp, u_n, w2, zw, k_s = prm[5], prm[6], prm[7], prm[8], prm[9], prm[10]
    f_v, f_c, v_c, v0, v_floor, p_min, p_band = prm[11], prm[12], prm[13], prm[14], prm[15], prm[16], prm[17]
    u_sp, du, pa, pb, x, v = y[0], y[1], y[2], y[3], y[4], y[5]
    dy = np.empty_like(y)
    uc, u_raw, e = _command(y, r, xl, u_open, prm, mc, mf)
    dy[0] = du
    dy[1] = w2 * (uc - u_sp) - zw * du
    q_a, q_b = valve_flows(u_sp, pa, pb, p_s, p_t, k_vp, k_vinp, u_n)
    va = v0 + a * x
    va = v_floor if v_floor > va else va
    vb = v0 - a * x
    vb = v_floor if v_floor > vb else vb
    dy[2] = _floor(pa, beta / va * (q_a - a * v), p_min, p_band)
    dy[3] = _floor(pb, beta / vb * (a * v - q_b), p_min, p_band)
    f_e = k_s * (x - xl)
    f_fr = f_v * v + (f_c * math.tanh(v / v_c) if f_c > 0 else 0.0)
    dy[4] = v
    dy[5] = (a * (pa - pb) - f_fr - f_e) / m
    nc, nf = mc.shape[1], mf.shape[1]
    if prm[22] != 0.0:
        frozen = prm[19] != 0.0 and abs(u_raw) > prm[18] and u_raw * e > 0
        ax = _matvec(mc[:nc], y, 6)
        for i in range(nc):
            dy[6 + i] = 0.0 if frozen else ax[i] + mc[nc, i] * e
    if prm[23] != 0.0:
        ax = _matvec(mf[:nf], y, 6 + nc)
        for i in range(nf):
            dy[6 + nc + i] = ax[i] + mf[nf, i] * r
    return dy


@njit(cache=True)
def commands(Y, r, xl, u_open, prm, mc, mf):
    """Saturated ``U_C`` [V] at every output time: ``Y`` (states, times), the signals one value per time."""
    out = np.empty(Y.shape[1])
    y = np.empty(Y.shape[0])
    for k in range(Y.shape[1]):
        for i in range(Y.shape[0]):
            y[i] = Y[i, k]
        out[k] = _command(y, r[k], xl[k], u_open[k], prm, mc, mf)[0]
    return out
