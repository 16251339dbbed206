"""The compiled right-hand side and integrators of the rotor model (:mod:`mechrepro.rotor`), numba, cached on disk.

The kernels live at module level, calling each other as globals: numba's on-disk cache keys a function defined
in a closure by its closure variables, and a closure holding another compiled function (as ``accel`` holds
``kzeta``) gets a new key in every process, so it was compiled again in each (seconds per process). Imported
on first use by :func:`mechrepro.rotor.simulate` (numba is loaded only then).

Examples
--------
>>> import math
>>> kzeta(math.pi / 6, 0.0) < 1.0, kzeta(0.0, 1.0)   # the open crack softens the rotor; no crack: 1
(True, 1.0)
"""

import math

import numpy as np
from numba import njit

__all__ = ["accel", "integrate", "integrate_adaptive", "kzeta"]


@njit(cache=True)
def kzeta(a, phi):
    """Breathing stiffness ``k_zeta/k`` of Eq. (2) (repaired) at crack half-angle ``a`` and angle ``phi`` [rad]."""
    if a == 0.0:
        return 1.0
    p = (phi + math.pi / 2 - a) % (2 * math.pi) - math.pi / 2 + a
    if p < math.pi / 2 - a:
        return 1 - a / math.pi + math.sin(4 * a) / (4 * math.pi)
    if p < math.pi / 2 + a:
        return (0.75 - a / (2 * math.pi) + math.sin(4 * a) / (8 * math.pi) + p / (2 * math.pi)
                - math.sin(4 * p) / (8 * math.pi) + (math.cos(p) / math.sin(p)) / math.pi
                * (math.cos(a) ** 4 - math.sin(p) ** 4))
    if p < 3 * math.pi / 2 - a:
        return 1.0
    return (1.75 - a / (2 * math.pi) + math.sin(4 * a) / (8 * math.pi) - p / (2 * math.pi)
            + math.sin(4 * p) / (8 * math.pi) - (math.cos(p) / math.sin(p)) / math.pi
            * (math.cos(a) ** 4 - math.sin(p) ** 4))


@njit(cache=True)
def accel(t, x, y, vx, vy, prm):
    """Accelerations of Eq. (4) at time ``t`` and state ``(x, y, vx, vy)``; ``prm`` the packed rotor and run-up."""
    c, e, a, beta, b0, ec, es, g, w0, lam, phi0, kzo, keo, sgn = prm
    rot = w0 * t + 0.5 * lam * t * t + phi0
    w = w0 + lam * t
    psi = rot + beta
    kz = kzeta(a, psi - math.atan2(y, x))
    frac = 0.0 if kzo == 1.0 else (1.0 - kz) / (1.0 - kzo)
    ke = 1.0 - (1.0 - keo) * frac
    cp, sp = math.cos(psi), math.sin(psi)
    kx, ky, kxy = kz * cp * cp + ke * sp * sp, kz * sp * sp + ke * cp * cp, (kz - ke) * sp * cp
    r2 = x * x + y * y
    nx = ec * (3 * x * x + y * y) + 2 * es * x * y + b0 * r2 * x
    ny = 2 * ec * x * y + es * (x * x + 3 * y * y) + b0 * r2 * y
    fx = g + e * (w * w * math.cos(rot) + lam * math.sin(rot))
    fy = e * (w * w * math.sin(rot) + sgn * lam * math.cos(rot))
    return fx - c * vx - kx * x - kxy * y - nx, fy - c * vy - ky * y - kxy * x - ny


@njit(cache=True)
def integrate(s0, t0, h, n, every, prm, out):
    """Classical RK4 with fixed step ``h`` for ``n`` steps, every ``every``-th state into ``out``; rows written."""
    x, y, vx, vy = s0[0], s0[1], s0[2], s0[3]
    t = t0
    k = 0
    for i in range(n + 1):
        if i % every == 0:
            out[k, 0], out[k, 1], out[k, 2], out[k, 3], out[k, 4] = t, x, y, vx, vy
            k += 1
        if i == n:
            break
        a1x, a1y = accel(t, x, y, vx, vy, prm)
        a2x, a2y = accel(t + h / 2, x + h / 2 * vx, y + h / 2 * vy, vx + h / 2 * a1x, vy + h / 2 * a1y, prm)
        a3x, a3y = accel(t + h / 2, x + h / 2 * (vx + h / 2 * a1x), y + h / 2 * (vy + h / 2 * a1y),
                         vx + h / 2 * a2x, vy + h / 2 * a2y, prm)
        a4x, a4y = accel(t + h, x + h * (vx + h / 2 * a2x), y + h * (vy + h / 2 * a2y),
                         vx + h * a3x, vy + h * a3y, prm)
        x += h * (vx + h / 6 * (a1x + a2x + a3x))
        y += h * (vy + h / 6 * (a1y + a2y + a3y))
        vx += h / 6 * (a1x + 2 * a2x + 2 * a3x + a4x)
        vy += h / 6 * (a1y + 2 * a2y + 2 * a3y + a4y)
        t = t0 + (i + 1) * h
    return k


@njit(cache=True)
def f(t, s, prm):
    """The state derivative of Eq. (4) as an array."""
    ax, ay = accel(t, s[0], s[1], s[2], s[3], prm)
    return np.array([s[2], s[3], ax, ay])


@njit(cache=True)
def integrate_adaptive(s0, t_out, rtol, atol, prm, out):
    """Dormand-Prince 5(4) with step control, states at ``t_out`` into ``out``; right-hand-side evaluations."""
    # Dormand-Prince 5(4), the method of scipy's RK45, with step control and cubic Hermite output
    c2, c3, c4, c5 = 1 / 5, 3 / 10, 4 / 5, 8 / 9
    a21 = 1 / 5
    a31, a32 = 3 / 40, 9 / 40
    a41, a42, a43 = 44 / 45, -56 / 15, 32 / 9
    a51, a52, a53, a54 = 19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729
    a61, a62, a63, a64, a65 = 9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656
    b1, b3, b4, b5, b6 = 35 / 384, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84
    e1, e3, e4, e5, e6, e7 = 71 / 57600, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40
    t, s = t_out[0], s0.copy()
    k1 = f(t, s, prm)
    h = 1e-3
    out[0, :] = s
    j = 1
    t_end = t_out[-1]
    nfev = 1
    while j < t_out.size:
        if t + h > t_end:
            h = t_end - t
        k2 = f(t + c2 * h, s + h * a21 * k1, prm)
        k3 = f(t + c3 * h, s + h * (a31 * k1 + a32 * k2), prm)
        k4 = f(t + c4 * h, s + h * (a41 * k1 + a42 * k2 + a43 * k3), prm)
        k5 = f(t + c5 * h, s + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4), prm)
        k6 = f(t + h, s + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5), prm)
        s_new = s + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6)
        k7 = f(t + h, s_new, prm)
        nfev += 6
        err_vec = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7)
        err = 0.0
        for i in range(4):
            sc = atol + rtol * max(abs(s[i]), abs(s_new[i]))
            err += (err_vec[i] / sc) ** 2
        err = math.sqrt(err / 4)
        if err <= 1.0:
            t_new = t + h
            while j < t_out.size and t_out[j] <= t_new + 1e-12:
                th = (t_out[j] - t) / h  # cubic Hermite between the two accepted points
                h00, h10 = 2 * th ** 3 - 3 * th ** 2 + 1, th ** 3 - 2 * th ** 2 + th
                h01, h11 = -2 * th ** 3 + 3 * th ** 2, th ** 3 - th ** 2
                out[j, :] = h00 * s + h10 * h * k1 + h01 * s_new + h11 * h * k7
                j += 1
            t, s, k1 = t_new, s_new, k7
            factor = 0.9 * err ** -0.2 if err > 0 else 10.0
            h *= min(10.0, max(0.2, factor))
        else:
            h *= max(0.2, 0.9 * err ** -0.2)
    return nfev
