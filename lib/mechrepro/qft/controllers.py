"""Controller structures for QFT loop shaping: gain, integrators, real and complex poles and zeros,
notches and lead-lag networks.

A controller of :class:`Structure` ``(r, n_z, n_p, n_cz, n_cp, n_n, n_ll)`` is

.. math::

    G(s) = \\frac{k \\prod_i (1 + s/z_i) \\prod_i (1 + 2\\zeta_i s/\\omega_i + s^2/\\omega_i^2)
           \\prod_i N_i(s) \\prod_i (1 + s/z^{ll}_i)}
           {s^r \\prod_j (1 + s/p_j) \\prod_j (1 + 2\\zeta_j s/\\omega_j + s^2/\\omega_j^2)
           \\prod_i (1 + s/p^{ll}_i)}

with the notch ``N(s) = (s²/ω² + 2ζ_z s/ω + 1)/(s²/ω² + 2ζ_p s/ω + 1)``
(``ζ_z < ζ_p``: a dip of ``20 log10(ζ_z/ζ_p)`` dB at ω) and the lead-lag
``(1 + s/z)/(1 + s/p)`` parameterised by its centre ``ω_m = √(z p)`` and ratio
``α = p/z`` (a lead for α > 1, a lag for α < 1). These are the elements of the
toolbox's loop-shaping environment (``lpshape``: real and complex poles and
zeros, integrators, lead/lag, notch). Every element has unit DC gain, so ``k``
is the low-frequency gain (times ``s^r``).

The search coordinates of :func:`~mechrepro.qft.design.design_controller` are
the base-10 logarithms of the gain, the corner frequencies (rad/s), the damping
ratios, the notch depth ``ζ_z/ζ_p`` and the lead-lag ratio.

References
----------
C. Borghesani, Y. Chait, O. Yaniv (2003), *QFT Frequency Domain Control Design
Toolbox, User's Guide*, Terasoft, ch. 6 "Design Elements".
"""

from __future__ import annotations

from dataclasses import dataclass, field

import control
import numpy as np

from ..validation import positive

__all__ = ["NAMED_STRUCTURES", "Structure", "as_structure", "controller_tf"]


@dataclass(frozen=True)
class Structure:
    """How many of each element a controller has (all counts >= 0).

    Parameters
    ----------
    integrators : int
        Poles at the origin, ``r``.
    zeros, poles : int
        Real zeros ``(1 + s/z)`` and real poles ``(1 + s/p)``.
    complex_zeros, complex_poles : int
        Complex pairs ``(1 + 2ζ s/ω + s²/ω²)`` in the numerator and the denominator.
    notches : int
        Notch filters (see the module docstring).
    lead_lags : int
        Lead-lag networks ``(1 + s/z)/(1 + s/p)``.
    fixed : control.TransferFunction, optional
        Elements held fixed: a factor of every controller of the structure that the search does not change
        (a notch placed by hand, a roll-off); ``G = fixed × (searched elements)``.

    Raises
    ------
    ValueError
        If a count is not an integer >= 0.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 6 "Design Elements" (the element types
    of ``lpshape``).

    Examples
    --------
    >>> Structure(zeros=1, complex_poles=1).n_vars   # k, z, (omega, zeta)
    4
    >>> as_structure("pi-lead")
    Structure(integrators=1, zeros=2, poles=1, complex_zeros=0, complex_poles=0, notches=0, lead_lags=0)
    """

    integrators: int = 0
    zeros: int = 0
    poles: int = 0
    complex_zeros: int = 0
    complex_poles: int = 0
    notches: int = 0
    lead_lags: int = 0
    fixed: object = field(default=None, compare=False, repr=False)

    def __post_init__(self):
        if self.fixed is not None:
            if not isinstance(self.fixed, control.LTI):
                raise ValueError(f"fixed must be a python-control system (the elements held fixed), got "
                                 f"{type(self.fixed).__name__}")
            from .frequency import tf_coefficients

            tf_coefficients(self.fixed)  # SISO, continuous time
            if not isinstance(self.fixed, control.TransferFunction):
                object.__setattr__(self, "fixed", control.tf(self.fixed))
        for name in ("integrators", "zeros", "poles", "complex_zeros", "complex_poles", "notches", "lead_lags"):
            v = getattr(self, name)
            if not isinstance(v, int | np.integer) or v < 0:
                raise ValueError(f"structure count {name} must be an integer >= 0, got {v!r}")

    @property
    def n_vars(self) -> int:
        """Number of search variables: gain, corners, damping ratios, notch depths, lead-lag ratios."""
        return (1 + self.zeros + self.poles + 2 * (self.complex_zeros + self.complex_poles) + 3 * self.notches
                + 2 * self.lead_lags)

    @property
    def relative_degree(self) -> int:
        """Denominator degree minus numerator degree (>= 0: proper)."""
        fixed = 0
        if self.fixed is not None:
            fixed = len(np.trim_zeros(self.fixed.den[0][0], "f")) - len(np.trim_zeros(self.fixed.num[0][0], "f"))
        return self.integrators + self.poles + 2 * self.complex_poles - self.zeros - 2 * self.complex_zeros + fixed

    def describe(self) -> str:
        """Elements in words, e.g. ``'1 integrator, 1 zero, 1 complex pole pair'``.

        Returns
        -------
        str
            The non-zero counts with their element names, comma-separated; ``'a gain'`` for a pure gain.

        Examples
        --------
        >>> Structure(integrators=1, zeros=2, notches=1).describe()
        '1 integrator, 2 zeros, 1 notch'
        >>> Structure().describe()
        'a gain'
        """
        words = ((self.integrators, "integrator"), (self.zeros, "zero"), (self.poles, "pole"),
                 (self.complex_zeros, "complex zero pair"), (self.complex_poles, "complex pole pair"),
                 (self.notches, "notch"), (self.lead_lags, "lead-lag"))
        parts = [f"{n} {w}{'' if n == 1 else ('es' if w == 'notch' else 's')}" for n, w in words if n]
        text = ", ".join(parts) or "a gain"
        if self.fixed is not None:
            text += f", fixed {self._fixed_text()}"
        return text

    def _fixed_text(self) -> str:
        """The fixed factor's poles and zeros in words."""
        z, p = self.fixed.zeros(), self.fixed.poles()
        def fmt(r):
            return "[" + ", ".join(f"{complex(v).real:.4g}{complex(v).imag:+.4g}j" if abs(complex(v).imag) > 0
                                   else f"{complex(v).real:.4g}" for v in r) + "]"
        return f"(zeros {fmt(z)}, poles {fmt(p)})"

    def search_box(self, gain_range, corner_range, zeta_range=(0.05, 2.0), *, depth_range=(1e-3, 0.9),
                   ratio_range=(1e-2, 1e2)) -> list[tuple[float, float]]:
        """Bounds of the search variables (log10 of each quantity).

        Parameters
        ----------
        gain_range : tuple of float
            ``(lo, hi)`` of the gain ``k`` [controller units times s^r], both > 0.
        corner_range : tuple of float
            ``(lo, hi)`` of every corner / natural frequency and lead-lag centre [rad/s], both > 0.
        zeta_range : tuple of float
            ``(lo, hi)`` of the damping ratios [-] of complex pairs and of the notch's ``ζ_p``.
        depth_range : tuple of float
            ``(lo, hi)`` of the notch depth ``ζ_z/ζ_p`` [-] (< 1 for a dip).
        ratio_range : tuple of float
            ``(lo, hi)`` of the lead-lag ratio ``α = p/z`` [-].

        Returns
        -------
        list of tuple
            ``(log10 lo, log10 hi)`` per variable, in the order of :meth:`decode`: gain, real zeros, real poles,
            ``(ω, ζ)`` per complex zero then complex pole pair, ``(ω, ζ_p, depth)`` per notch, ``(ω_m, α)`` per
            lead-lag.

        Raises
        ------
        ValueError
            If a range has a value that is not finite and positive, or its ``lo`` is not below its ``hi``.

        Examples
        --------
        >>> Structure(integrators=1, zeros=1).search_box((0.1, 100.0), (1.0, 1000.0))
        [(-1.0, 2.0), (0.0, 3.0)]
        """
        g = [tuple(np.log10(positive("gain_range", gain_range)).tolist())]
        c = tuple(np.log10(positive("corner_range", corner_range)).tolist())
        zt = tuple(np.log10(positive("zeta_range", zeta_range)).tolist())
        dp = tuple(np.log10(positive("depth_range", depth_range)).tolist())
        ra = tuple(np.log10(positive("ratio_range", ratio_range)).tolist())
        for name, r in (("gain_range", g[0]), ("corner_range", c), ("zeta_range", zt), ("depth_range", dp),
                        ("ratio_range", ra)):
            if not r[1] > r[0]:
                raise ValueError(f"{name} must be (lo, hi) with lo < hi")
        return (g + [c] * (self.zeros + self.poles) + [c, zt] * (self.complex_zeros + self.complex_poles)
                + [c, zt, dp] * self.notches + [c, ra] * self.lead_lags)

    def decode(self, x) -> dict:
        """The elements of one controller from its search vector (log10 values).

        Parameters
        ----------
        x : array_like
            (n_vars,) or (n_vars, S) search coordinates: log10 of the gain, corner frequencies [rad/s], damping
            ratios, notch depths and lead-lag ratios, in the order of :meth:`search_box`.

        Returns
        -------
        dict
            ``gain`` (S,), ``zeros`` (n_z, S) [rad/s], ``poles`` (n_p, S) [rad/s], ``complex_zeros`` and
            ``complex_poles`` ((n, S) natural frequencies [rad/s], (n, S) damping ratios),
            ``notches`` ((n, S) frequencies [rad/s], ``ζ_z``, ``ζ_p``), ``lead_lags`` ((n, S) ``z``, ``p``
            [rad/s], from the centre ``ω_m = √(z p)`` and ratio ``α = p/z``).

        Raises
        ------
        ValueError
            If ``x`` does not have :attr:`n_vars` entries (rows).

        Examples
        --------
        >>> e = Structure(zeros=1, lead_lags=1).decode([1.0, 0.0, 1.0, 2.0])   # k = 10, z = 1, omega_m = 10, 100
        >>> float(e["gain"][0]), float(e["zeros"][0, 0])
        (10.0, 1.0)
        >>> [round(float(v[0, 0]), 6) for v in e["lead_lags"]]
        [1.0, 100.0]
        """
        X = 10.0 ** np.asarray(x, float)
        if X.ndim == 1:
            X = X[:, None]
        if X.shape[0] != self.n_vars:
            raise ValueError(f"search vector has {X.shape[0]} entries, the structure {self.n_vars}")
        i = 1
        out = {"gain": X[0]}
        out["zeros"] = X[i:i + self.zeros]
        i += self.zeros
        out["poles"] = X[i:i + self.poles]
        i += self.poles
        cz = X[i:i + 2 * self.complex_zeros]
        out["complex_zeros"] = (cz[0::2], cz[1::2])
        i += 2 * self.complex_zeros
        cp = X[i:i + 2 * self.complex_poles]
        out["complex_poles"] = (cp[0::2], cp[1::2])
        i += 2 * self.complex_poles
        nt = X[i:i + 3 * self.notches]
        out["notches"] = (nt[0::3], nt[1::3] * nt[2::3], nt[1::3])  # (omega, zeta_z = depth zeta_p, zeta_p)
        i += 3 * self.notches
        ll = X[i:i + 2 * self.lead_lags]
        wm, ratio = ll[0::2], ll[1::2]
        out["lead_lags"] = (wm / np.sqrt(ratio), wm * np.sqrt(ratio))  # (z, p)
        return out

    def response(self, x, s) -> np.ndarray:
        """Batch frequency responses ``G(s)`` of candidate controllers.

        Parameters
        ----------
        x : array_like
            (n_vars, S) search coordinates of S candidates (log10 values, see :meth:`decode`).
        s : array_like
            (n_f,) complex frequencies, ``s = jω`` [rad/s].

        Returns
        -------
        numpy.ndarray
            (S, n_f) complex responses.

        Raises
        ------
        ValueError
            If ``x`` does not have :attr:`n_vars` rows.

        Examples
        --------
        >>> g = Structure(integrators=1, zeros=1).response([[0.0], [0.0]], [1j])   # (1 + s)/s at 1 rad/s
        >>> complex(g[0, 0])
        (1-1j)
        """
        e = self.decode(x)
        s = np.asarray(s, complex)[None, :]
        g = e["gain"][:, None] * np.ones_like(s)
        for z in e["zeros"]:
            g = g * (1 + s / z[:, None])
        for p in e["poles"]:
            g = g / (1 + s / p[:, None])
        for w, z in zip(*e["complex_zeros"], strict=True):
            g = g * (1 + 2 * z[:, None] * s / w[:, None] + (s / w[:, None]) ** 2)
        for w, z in zip(*e["complex_poles"], strict=True):
            g = g / (1 + 2 * z[:, None] * s / w[:, None] + (s / w[:, None]) ** 2)
        for w, zz, zp in zip(*e["notches"], strict=True):
            q = (s / w[:, None]) ** 2 + 1
            g = g * (q + 2 * zz[:, None] * s / w[:, None]) / (q + 2 * zp[:, None] * s / w[:, None])
        for z, p in zip(*e["lead_lags"], strict=True):
            g = g * (1 + s / z[:, None]) / (1 + s / p[:, None])
        g = g / s ** self.integrators
        if self.fixed is not None:
            num, den = self.fixed.num[0][0], self.fixed.den[0][0]
            g = g * (np.polyval(num, s) / np.polyval(den, s))
        return g

    def polynomials(self, x) -> tuple[np.ndarray, np.ndarray]:
        """Batch numerator and denominator coefficients (descending powers of s) of candidate controllers.

        Parameters
        ----------
        x : array_like
            (n_vars, S) search coordinates (log10 values, see :meth:`decode`).

        Returns
        -------
        num, den : numpy.ndarray
            (S, n + 1) coefficient arrays, left-padded with zeros to a common length.

        Raises
        ------
        ValueError
            If ``x`` does not have :attr:`n_vars` rows.

        Examples
        --------
        >>> num, den = Structure(integrators=1, poles=1).polynomials([[1.0], [1.0]])   # 10/(s (1 + s/10))
        >>> num.tolist(), den.tolist()
        ([[0.0, 0.0, 10.0]], [[0.1, 1.0, 0.0]])
        """
        e = self.decode(x)
        S = e["gain"].size
        one = np.ones((S, 1))
        num, den = e["gain"][:, None] * one, one.copy()

        def times(c, factor):
            out = np.zeros((S, c.shape[1] + factor.shape[1] - 1))
            for j in range(factor.shape[1]):
                out[:, j:j + c.shape[1]] += c * factor[:, j:j + 1]
            return out

        def first(c):  # 1 + s/c  ->  [1/c, 1]
            return np.column_stack([1.0 / c, np.ones(S)])

        def second(w, z):  # s^2/w^2 + 2 z s/w + 1
            return np.column_stack([1.0 / w ** 2, 2.0 * z / w, np.ones(S)])

        for z in e["zeros"]:
            num = times(num, first(z))
        for p in e["poles"]:
            den = times(den, first(p))
        for w, z in zip(*e["complex_zeros"], strict=True):
            num = times(num, second(w, z))
        for w, z in zip(*e["complex_poles"], strict=True):
            den = times(den, second(w, z))
        for w, zz, zp in zip(*e["notches"], strict=True):
            num = times(num, second(w, zz))
            den = times(den, second(w, zp))
        for z, p in zip(*e["lead_lags"], strict=True):
            num = times(num, first(z))
            den = times(den, first(p))
        if self.integrators:
            den = np.concatenate([den, np.zeros((S, self.integrators))], axis=1)
        if self.fixed is not None:
            num = times(num, np.broadcast_to(np.asarray(self.fixed.num[0][0], float), (S, len(self.fixed.num[0][0]))))
            den = times(den, np.broadcast_to(np.asarray(self.fixed.den[0][0], float), (S, len(self.fixed.den[0][0]))))
        n = max(num.shape[1], den.shape[1])
        return (np.pad(num, ((0, 0), (n - num.shape[1], 0))), np.pad(den, ((0, 0), (n - den.shape[1], 0))))

    def encode(self, G, *, rtol: float = 1e-6) -> np.ndarray:
        """The search vector of a controller of this structure (the inverse of :meth:`decode`).

        Parameters
        ----------
        G : control LTI
            A controller with the structure's elements (the fixed factor included when the structure has one:
            it is divided out): ``integrators`` poles at 0, real zeros and poles and complex pairs in the left
            half-plane, a positive gain ``k``.
        rtol : float
            Relative tolerance of a pole at 0 and of a real root.

        Returns
        -------
        numpy.ndarray
            (n_vars,) log10 values in the order of :meth:`search_box`.

        Raises
        ------
        ValueError
            For a structure with notches or lead-lags (their split of zeros and poles is not unique), or a
            controller whose poles and zeros do not match the structure's counts, lie in the right
            half-plane, or whose gain is not positive.

        Examples
        --------
        >>> st = Structure(zeros=1, complex_poles=1)
        >>> x = st.encode(control.tf([379 / 42, 379], [1 / 247 ** 2, 1 / 247, 1]))
        >>> np.round(10 ** x, 6).tolist()   # k, z [rad/s], omega [rad/s], zeta
        [379.0, 42.0, 247.0, 0.5]
        """
        if self.notches or self.lead_lags:
            raise ValueError("encode supports integrators, real and complex zeros and poles (no notches, lead-lags)")
        from .frequency import tf_coefficients

        num, den = tf_coefficients(G)
        num, den = np.trim_zeros(num, "f"), np.trim_zeros(den, "f")
        if self.fixed is not None:  # divide the fixed factor out: its zeros from the numerator, poles from den
            num = np.polymul(num, self.fixed.den[0][0])
            den = np.polymul(den, self.fixed.num[0][0])
            g = control.minreal(control.tf(num, den), tol=rtol, verbose=False)
            num, den = (np.trim_zeros(np.asarray(c[0][0], float), "f") for c in (g.num, g.den))
        zs, ps = np.roots(num), np.roots(den)
        scale = max(1.0, float(np.max(np.abs(np.r_[zs, ps])))) if zs.size + ps.size else 1.0
        at0 = np.abs(ps) <= rtol * scale
        if int(at0.sum()) != self.integrators or np.any(np.abs(zs) <= rtol * scale):
            raise ValueError(f"the controller has {int(at0.sum())} poles at 0 (or a zero at 0); the structure "
                             f"{self.integrators} integrators")
        ps = ps[~at0]

        def split(r, n_real, n_complex, what):
            if np.any(r.real >= 0):
                raise ValueError(f"the controller has {what} in the closed right half-plane: not encodable")
            real = np.abs(r.imag) <= rtol * np.abs(r)
            upper = r[~real & (r.imag > 0)]
            if int(real.sum()) != n_real or upper.size != n_complex:
                raise ValueError(f"the controller has {int(real.sum())} real and {upper.size} complex pairs of "
                                 f"{what}; the structure {n_real} and {n_complex}")
            corners = np.sort(-r[real].real)
            wn = np.abs(upper)
            return corners, wn, -upper.real / wn

        z_r, z_w, z_z = split(zs, self.zeros, self.complex_zeros, "zeros")
        p_r, p_w, p_z = split(ps, self.poles, self.complex_poles, "poles")
        k = num[0] / den[0] * np.prod(-zs).real / np.prod(-ps).real
        if not k > 0:
            raise ValueError(f"the controller's gain k must be positive, got {k:g}")
        cz = np.column_stack([z_w, z_z]).ravel() if z_w.size else np.array([])
        cp = np.column_stack([p_w, p_z]).ravel() if p_w.size else np.array([])
        return np.log10(np.concatenate([[k], z_r, p_r, cz, cp]))

    def transfer_function(self, x) -> control.TransferFunction:
        """The controller of one search vector.

        Parameters
        ----------
        x : array_like
            (n_vars,) search coordinates (log10 values, see :meth:`decode`).

        Returns
        -------
        control.TransferFunction
            ``G(s)`` with the leading zero coefficients trimmed.

        Raises
        ------
        ValueError
            If ``x`` does not have :attr:`n_vars` entries.

        Examples
        --------
        >>> G = Structure(zeros=1, poles=1).transfer_function([0.0, 0.0, 1.0])   # (1 + s)/(1 + s/10)
        >>> float(G.dcgain()), [float(p) for p in G.poles().real]
        (1.0, [-10.0])
        """
        num, den = self.polynomials(np.asarray(x, float).reshape(-1, 1))
        num, den = np.trim_zeros(num[0], "f"), np.trim_zeros(den[0], "f")
        return control.tf(num, den)


NAMED_STRUCTURES = {
    "p": Structure(),
    "pi": Structure(integrators=1, zeros=1),
    "pi-pole": Structure(integrators=1, zeros=1, poles=1),
    "pi-lead": Structure(integrators=1, zeros=2, poles=1),
    "lead": Structure(zeros=1, poles=1),
    "lead-lag": Structure(lead_lags=1),
    "pi-lead-lag": Structure(integrators=1, zeros=1, lead_lags=1),
    "zero-complex-pole": Structure(zeros=1, complex_poles=1),
    "pi-complex-pole": Structure(integrators=1, zeros=2, complex_poles=1),
    "pi-lead-notch": Structure(integrators=1, zeros=2, poles=1, notches=1),
}


def as_structure(structure) -> Structure:
    """A :class:`Structure` from a name, a tuple ``(integrators, zeros, poles)``, a dict or a Structure.

    Parameters
    ----------
    structure : str, tuple, dict or Structure
        A key of :data:`NAMED_STRUCTURES`, ``(r, n_z, n_p)`` (real elements only, as in
        earlier versions), keyword counts of :class:`Structure`, or a Structure.

    Returns
    -------
    Structure
        The structure (the same object when given one; a shared one of :data:`NAMED_STRUCTURES` for a name).

    Raises
    ------
    ValueError
        For an unknown name or negative counts.

    Examples
    --------
    >>> as_structure((1, 4, 4)).n_vars
    9
    """
    if isinstance(structure, Structure):
        return structure
    if isinstance(structure, str):
        if structure not in NAMED_STRUCTURES:
            raise ValueError(f"structure must be one of {sorted(NAMED_STRUCTURES)}, a tuple (integrators, zeros, "
                             f"poles), a dict or a qft.Structure, got {structure!r}")
        return NAMED_STRUCTURES[structure]
    if isinstance(structure, dict):
        return Structure(**structure)
    try:
        r, nz, npol = (int(x) for x in structure)
    except Exception as exc:  # noqa: BLE001
        raise ValueError(f"structure must be a name or (integrators, zeros, poles), got {structure!r}") from exc
    return Structure(integrators=r, zeros=nz, poles=npol)


def controller_tf(gain: float, *, integrators: int = 0, zeros=(), poles=(), complex_zeros=(), complex_poles=(),
                  notches=(), lead_lags=()) -> control.TransferFunction:
    """A controller in the element form of this module, as a ``control.TransferFunction``.

    Parameters
    ----------
    gain : float
        ``k`` (> 0) [controller units times s^r]: the low-frequency gain, every element having unit DC gain.
    integrators : int
        Poles at the origin, ``r`` (>= 0).
    zeros, poles : sequence of float
        Real corner frequencies ``z`` and ``p`` [rad/s] of ``(1 + s/z)``, ``(1 + s/p)``.
    complex_zeros, complex_poles : sequence of (float, float)
        ``(ω, ζ)`` of ``(1 + 2ζ s/ω + s²/ω²)``, ω [rad/s], ζ [-].
    notches : sequence of (float, float, float)
        ``(ω, ζ_z, ζ_p)`` of a notch ``(s²/ω² + 2ζ_z s/ω + 1)/(s²/ω² + 2ζ_p s/ω + 1)``, ω [rad/s]; its dip at ω
        is ``20 log10(ζ_z/ζ_p)`` [dB].
    lead_lags : sequence of (float, float)
        ``(z, p)`` [rad/s] of ``(1 + s/z)/(1 + s/p)``.

    Returns
    -------
    control.TransferFunction
        ``G(s)`` in polynomial form.

    Raises
    ------
    ValueError
        If ``gain`` or an element parameter is not finite and positive, or ``integrators`` is not an integer >= 0.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 6 "Design Elements".

    Examples
    --------
    >>> G = controller_tf(10.0, zeros=[2.0], complex_poles=[(100.0, 0.5)])
    >>> float(G.dcgain()), [round(float(p.real), 6) for p in G.poles()]
    (10.0, [-50.0, -50.0])
    >>> N = controller_tf(1.0, notches=[(10.0, 0.05, 0.5)])   # a 20 dB notch at 10 rad/s
    >>> round(float(20 * np.log10(abs(N(10j)))), 6)
    -20.0
    """
    k = float(positive("gain", gain))
    if not isinstance(integrators, int | np.integer) or integrators < 0:
        raise ValueError(f"integrators must be an integer >= 0, got {integrators!r}")
    num, den = np.array([k]), np.array([1.0])
    for z in zeros:
        num = np.polymul(num, [1.0 / float(positive("zero", z)), 1.0])
    for p in poles:
        den = np.polymul(den, [1.0 / float(positive("pole", p)), 1.0])
    for w, z in complex_zeros:
        w, z = float(positive("complex zero frequency", w)), float(positive("complex zero damping", z))
        num = np.polymul(num, [1.0 / w ** 2, 2.0 * z / w, 1.0])
    for w, z in complex_poles:
        w, z = float(positive("complex pole frequency", w)), float(positive("complex pole damping", z))
        den = np.polymul(den, [1.0 / w ** 2, 2.0 * z / w, 1.0])
    for w, zz, zp in notches:
        w, zz, zp = (float(positive("notch parameter", v)) for v in (w, zz, zp))
        num = np.polymul(num, [1.0 / w ** 2, 2.0 * zz / w, 1.0])
        den = np.polymul(den, [1.0 / w ** 2, 2.0 * zp / w, 1.0])
    for z, p in lead_lags:
        num = np.polymul(num, [1.0 / float(positive("lead-lag zero", z)), 1.0])
        den = np.polymul(den, [1.0 / float(positive("lead-lag pole", p)), 1.0])
    den = np.polymul(den, np.r_[1.0, np.zeros(int(integrators))])
    return control.tf(num, den)
