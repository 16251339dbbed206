"""A dimensionless Jeffcott rotor with a breathing transverse crack under run-up.

The model of the cracked-rotor paper of SV-JME 64 (2018) 10, Eqs. (1)-(6),
with the repairs and choices it leaves open (each stated here):

- **Crack-direction stiffness, Eq. (2).** The extracted second branch reads
  ``... - sin(4 pi)/(8 pi) ...``; it must be ``sin(4 phi)/(8 pi)`` (the mirror
  of the fourth branch), which makes ``k_zeta(alpha, phi)`` continuous over
  the revolution (:func:`crack_stiffness`; tested at the four branch points).
  Its open value ``1 - alpha/pi + sin(4 alpha)/(4 pi)`` is exactly the ratio
  of the second moment of area of the shaft section without the circular
  segment of half-angle alpha, about the centre axis parallel to the crack
  edge, to that of the full circle.
- **The other stiffness terms of Eq. (3)** are not given. ``k_eta`` is taken
  the same way, from the second moment of the cracked section about the
  perpendicular centre axis (:func:`open_crack_stiffness`), and it breathes
  with the same opening fraction as ``k_zeta``; ``k_zeta_eta = 0`` because
  the open section is symmetric about the crack direction. The neutral-axis
  shift is neglected, as in Eq. (2).
- **Nonlinear restoring forces** ``N_x, N_y`` (cited, not given): the form of
  Yamamoto and Ishida, *Linear and Nonlinear Rotordynamics* (Wiley, 2001),
  derived from the potential
  ``U = eps_c (x^3 + x y^2) + eps_s (x^2 y + y^3) + beta0 (x^2 + y^2)^2 / 4``:
  ``N_x = eps_c (3x^2 + y^2) + 2 eps_s x y + beta0 (x^2 + y^2) x`` and
  ``N_y = 2 eps_c x y + eps_s (x^2 + 3y^2) + beta0 (x^2 + y^2) y``.
- **Angles.** The rotor turns by ``Phi(t) = omega0 t + lambda t^2 / 2 + phi0``;
  the crack direction is ``Phi + beta`` (beta: crack against unbalance); the
  breathing angle of Eq. (2) is ``phi = Phi + beta - theta`` with theta the
  whirl (inclination) angle ``atan2(y, x)``, and Eq. (3) turns the crack-frame
  stiffness by the crack direction ``Phi + beta``.
- **Unbalance.** The inertia force of the eccentric mass is
  ``e (omega^2 cos Phi + lambda sin Phi, omega^2 sin Phi - lambda cos Phi)``;
  the extracted Eq. (4) prints ``+ e lambda cos`` in the second line, which
  is the sign of the tangential term reversed.
- x is vertical: the gravity term of Eq. (4) is +1 (static deflection
  ``delta = m g / k`` is the length unit); time is in ``1/omega_n``.

The integrators are compiled with numba (:func:`simulate`): a fixed-step RK4,
and an adaptive Dormand-Prince 5(4), the scheme of scipy's RK45, which copes
with the kinks of the breathing stiffness; ``benchmarks/rotor_benchmark.py``
compares the latter with ``scipy.integrate.solve_ivp`` on a plain Python
right-hand side at equal accuracy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def _alpha(alpha):
    a = float(alpha)
    if not 0 <= a < math.pi / 2:
        raise ValueError(f"the crack half-angle must lie in [0, pi/2), got {alpha!r}")
    return a


def crack_stiffness(alpha: float, phi) -> np.ndarray:
    """``k_zeta(alpha, phi) / k`` of Eq. (2) (repaired), for any angle phi [rad] (2 pi periodic).

    Open (``-pi/2 + alpha <= phi < pi/2 - alpha``), closing, closed and opening branches.
    """
    a = _alpha(alpha)
    p = np.mod(np.asarray(phi, dtype=float) + math.pi / 2 - a, 2 * math.pi) - math.pi / 2 + a
    open_value = 1 - a / math.pi + math.sin(4 * a) / (4 * math.pi)
    out = np.ones_like(p)
    if a == 0:
        return out if out.ndim else float(out)
    is_open = p < math.pi / 2 - a
    closing = (p >= math.pi / 2 - a) & (p < math.pi / 2 + a)
    opening = (p >= 3 * math.pi / 2 - a) & (p < 3 * math.pi / 2 + a)
    out[is_open] = open_value
    with np.errstate(divide="ignore", invalid="ignore"):
        pc = p[closing]
        out[closing] = (0.75 - a / (2 * math.pi) + math.sin(4 * a) / (8 * math.pi) + pc / (2 * math.pi)
                        - np.sin(4 * pc) / (8 * math.pi) + (np.cos(pc) / np.sin(pc)) / math.pi
                        * (math.cos(a) ** 4 - np.sin(pc) ** 4))
        po = p[opening]
        out[opening] = (1.75 - a / (2 * math.pi) + math.sin(4 * a) / (8 * math.pi) - po / (2 * math.pi)
                        + np.sin(4 * po) / (8 * math.pi) - (np.cos(po) / np.sin(po)) / math.pi
                        * (math.cos(a) ** 4 - np.sin(po) ** 4))
    return out if out.ndim else float(out)


def open_crack_stiffness(alpha: float) -> tuple[float, float]:
    """Stiffness ratios ``(k_zeta, k_eta)`` of the fully open crack: second moments of area of the
    circle minus the circular segment of half-angle alpha, about the centre axes parallel and
    perpendicular to the crack edge, over ``pi R^4 / 4`` (neutral-axis shift neglected)."""
    a = _alpha(alpha)
    # segment: polar angle in [pi/2 - a, pi/2 + a], cut by the chord y = cos(a) (unit radius)
    from scipy.integrate import quad

    def strip(y, power):  # integral over the chord strip at height y of x^power dx
        half = math.sqrt(max(1 - y * y, 0.0))
        return 2 * half ** (power + 1) / (power + 1)

    i0 = math.pi / 4
    ix = quad(lambda y: y * y * strip(y, 0), math.cos(a), 1.0)[0]  # about the axis parallel to the chord
    iy = quad(lambda y: strip(y, 2), math.cos(a), 1.0)[0]  # about the perpendicular axis
    return 1 - ix / i0, 1 - iy / i0


def crack_depth_ratio(alpha: float) -> float:
    """Depth of the segment crack of half-angle alpha over the shaft diameter: ``(1 - cos alpha) / 2``."""
    return (1 - math.cos(_alpha(alpha))) / 2


def nonlinear_forces(x, y, beta0: float, eps_c: float, eps_s: float):
    """``N_x, N_y`` of Yamamoto & Ishida (2001), from the potential in the module docstring."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    r2 = x * x + y * y
    nx = eps_c * (3 * x * x + y * y) + 2 * eps_s * x * y + beta0 * r2 * x
    ny = 2 * eps_c * x * y + eps_s * (x * x + 3 * y * y) + beta0 * r2 * y
    return nx, ny


@dataclass(frozen=True)
class Rotor:
    """Dimensionless parameters of Eq. (4)."""

    damping: float = 0.1  # c
    unbalance: float = 0.1  # e
    alpha: float = math.pi / 6  # crack half-angle (0: no crack)
    beta: float = 0.0  # angle between crack direction and unbalance
    beta0: float = 0.1  # symmetric nonlinear coefficient
    eps_c: float = 0.1  # asymmetric nonlinear coefficients
    eps_s: float = 0.1
    gravity: float = 1.0  # the 1 of Eq. (4)

    def __post_init__(self):
        _alpha(self.alpha)
        if self.damping < 0 or self.unbalance < 0:
            raise ValueError("damping and unbalance must be non-negative")


@dataclass(frozen=True)
class Response:
    """Run-up response: time, displacements, speed, rotation angle and breathing angle."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    omega: np.ndarray
    rotation: np.ndarray
    breathing: np.ndarray


def rhs_python(t, s, rotor: Rotor, omega0: float, lam: float, phi0: float, kz_open: float, ke_open: float):
    """Right-hand side of Eq. (4) in plain Python (the reference of the benchmark and tests)."""
    x, y, vx, vy = s
    rot = omega0 * t + 0.5 * lam * t * t + phi0
    w = omega0 + lam * t
    psi = rot + rotor.beta
    theta = math.atan2(y, x)
    kz = float(crack_stiffness(rotor.alpha, psi - theta))
    frac = 0.0 if kz_open == 1.0 else (1.0 - kz) / (1.0 - kz_open)
    ke = 1.0 - (1.0 - ke_open) * frac
    c2, s2 = math.cos(psi) ** 2, math.sin(psi) ** 2
    kx, ky, kxy = kz * c2 + ke * s2, kz * s2 + ke * c2, (kz - ke) * math.sin(psi) * math.cos(psi)
    nx, ny = nonlinear_forces(x, y, rotor.beta0, rotor.eps_c, rotor.eps_s)
    e = rotor.unbalance
    fx = rotor.gravity + e * (w * w * math.cos(rot) + lam * math.sin(rot))
    fy = e * (w * w * math.sin(rot) - lam * math.cos(rot))
    ax = fx - rotor.damping * vx - kx * x - kxy * y - float(nx)
    ay = fy - rotor.damping * vy - ky * y - kxy * x - float(ny)
    return [vx, vy, ax, ay]


def _kernel():
    from numba import njit

    @njit(cache=True)
    def kzeta(a, phi):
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
        c, e, a, beta, b0, ec, es, g, w0, lam, phi0, kzo, keo = prm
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
        fy = e * (w * w * math.sin(rot) - lam * math.cos(rot))
        return fx - c * vx - kx * x - kxy * y - nx, fy - c * vy - ky * y - kxy * x - ny

    @njit(cache=True)
    def integrate(s0, t0, h, n, every, prm, out):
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
            t += h
        return k

    @njit(cache=True)
    def f(t, s, prm):
        ax, ay = accel(t, s[0], s[1], s[2], s[3], prm)
        return np.array([s[2], s[3], ax, ay])

    @njit(cache=True)
    def integrate_adaptive(s0, t_out, rtol, atol, prm, out):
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
        j = 0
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

    return integrate, integrate_adaptive


_INTEGRATE = None


def simulate(rotor: Rotor, omega0: float, lam: float, t_end: float, *, phi0: float = 0.0, step: float = 0.01,
             sample_every: int = 5, state0=None, rtol: float | None = None) -> Response:
    """Integrate Eq. (4) from ``t = 0`` to ``t_end`` (dimensionless time) during a run-up
    ``omega = omega0 + lam t``, compiled with numba: a fixed-step RK4 of ``step``, or, with
    ``rtol``, an adaptive Dormand-Prince 5(4) (scipy's RK45 scheme; atol = rtol / 100) with
    output every ``step * sample_every``. The state starts at the static deflection
    (x = gravity, y = 0) at rest unless ``state0`` = (x, y, vx, vy) is given.
    """
    global _INTEGRATE
    if not (t_end > 0 and step > 0 and sample_every >= 1):
        raise ValueError("t_end and step must be positive, sample_every at least 1")
    if lam < 0 or omega0 < 0:
        raise ValueError("this model runs up: omega0 and lam must be non-negative")
    if _INTEGRATE is None:
        _INTEGRATE = _kernel()
    kz_open, ke_open = open_crack_stiffness(rotor.alpha)
    prm = np.array([rotor.damping, rotor.unbalance, rotor.alpha, rotor.beta, rotor.beta0, rotor.eps_c, rotor.eps_s,
                    rotor.gravity, omega0, lam, phi0, kz_open, ke_open])
    s0 = np.array(state0 if state0 is not None else [rotor.gravity, 0.0, 0.0, 0.0], dtype=float)
    if rtol is not None:  # adaptive Dormand-Prince 5(4), output every sample_every * step
        t = np.linspace(0.0, t_end, int(math.ceil(t_end / (step * sample_every))) + 1)
        states = np.empty((t.size, 4))
        _INTEGRATE[1](s0, t, rtol, rtol * 1e-2, prm, states)
        x, y = states[:, 0], states[:, 1]
    else:  # fixed-step RK4
        n = int(math.ceil(t_end / step))
        out = np.empty((n // sample_every + 2, 5))
        k = _INTEGRATE[0](s0, 0.0, t_end / n, n, sample_every, prm, out)
        t, x, y = out[:k, 0], out[:k, 1], out[:k, 2]
    rot = omega0 * t + 0.5 * lam * t * t + phi0
    return Response(t, x, y, omega0 + lam * t, rot, rot + rotor.beta - np.arctan2(y, x))


def static_deflection(rotor: Rotor) -> tuple[float, float]:
    """Static position ``(x, y)`` of the uncracked nonlinear rotor under gravity (dimensionless):
    the root of ``x + N_x = gravity, y + N_y = 0`` (Eq. 4 at rest with ``k = 1``). The
    asymmetric term ``eps_s`` pushes it sideways: ``N_y(x, 0) = eps_s x^2``. It is the natural
    starting state of a run-up from rest."""
    from scipy.optimize import root

    def balance(s):
        nx, ny = nonlinear_forces(s[0], s[1], rotor.beta0, rotor.eps_c, rotor.eps_s)
        return [s[0] + float(nx) - rotor.gravity, s[1] + float(ny)]

    sol = root(balance, [rotor.gravity, 0.0], tol=1e-13)
    if np.max(np.abs(balance(sol.x))) > 1e-10:  # judged by the residual (the solver may stall at 1e-16)
        raise ValueError(f"no static equilibrium found near the linear deflection: {sol.message}")
    return float(sol.x[0]), float(sol.x[1])


def opening_degree(response: Response, crack_depth: float, length: float) -> np.ndarray:
    """Crack opening and closing degree, Eqs. (5)-(6): ``p = tau cos(phi)`` with
    ``tau = 4 a R / sqrt(l^2 + 4 R^2)`` and ``R = sqrt(x^2 + y^2)`` while the crack faces the
    tension side (``|phi| <= pi/2``), 0 otherwise (same length unit for a, l and R)."""
    r = np.hypot(response.x, response.y)
    tau = 4 * crack_depth * r / np.sqrt(length ** 2 + 4 * r ** 2)
    phi = np.mod(response.breathing + math.pi, 2 * math.pi) - math.pi
    return np.where(np.abs(phi) <= math.pi / 2, tau * np.cos(phi), 0.0)


def simply_supported_critical_speed(shaft_diameter: float, shaft_length: float, disc_diameter: float,
                                    disc_thickness: float, modulus: float = 206e9, density: float = 7850.0,
                                    disc_position: float | None = None) -> float:
    """First critical speed [Hz] of a massless simply supported shaft carrying a disc:
    ``sqrt(k / m) / 2 pi`` with the bending stiffness at the disc, ``k = 3 E I L / (a^2 b^2)``
    (``48 E I / L^3`` at midspan), ``I = pi d^4 / 64``, and the disc mass (SI units).
    The shaft's own mass and the bearings' compliance are neglected (both lower it)."""
    for name, v in (("shaft_diameter", shaft_diameter), ("shaft_length", shaft_length),
                    ("disc_diameter", disc_diameter), ("disc_thickness", disc_thickness), ("modulus", modulus),
                    ("density", density)):
        if not v > 0:
            raise ValueError(f"{name} must be positive, got {v!r}")
    a = shaft_length / 2 if disc_position is None else float(disc_position)
    if not 0 < a < shaft_length:
        raise ValueError("the disc must sit between the bearings")
    b = shaft_length - a
    i = math.pi * shaft_diameter ** 4 / 64
    k = 3 * modulus * i * shaft_length / (a * a * b * b)
    m = density * math.pi * disc_diameter ** 2 / 4 * disc_thickness
    return math.sqrt(k / m) / (2 * math.pi)


def opening_events(p) -> np.ndarray:
    """Indices at which the crack starts to open: ``p`` (Eq. 6) rises from 0 to a positive value."""
    p = np.asarray(p, dtype=float)
    return np.flatnonzero((p[1:] > 0) & (p[:-1] <= 0)) + 1


def revolution_envelope(response: Response, values) -> tuple[np.ndarray, np.ndarray]:
    """The largest of ``values`` within each complete revolution of the rotor: the time at the
    start of each revolution and that maximum (the envelope a plot of p(t) shows)."""
    v = np.asarray(values, dtype=float)
    if v.shape != response.t.shape:
        raise ValueError("values must be sampled on the response's times")
    turn = np.floor((response.rotation - response.rotation[0]) / (2 * math.pi)).astype(int)
    bounds = np.concatenate([[0], np.flatnonzero(np.diff(turn)) + 1])  # first sample of each revolution
    if bounds.size < 2:
        raise ValueError("the response covers less than one complete revolution")
    peaks = np.maximum.reduceat(v, bounds)[:-1]  # the last revolution is incomplete
    return response.t[bounds[:-1]], peaks
