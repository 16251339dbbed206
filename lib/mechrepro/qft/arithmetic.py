"""Template arithmetic and the outer-inner cascaded design: products, sums and closed loops of plant sets.

The QFT toolbox builds the plant sets of cascaded and multi-element loops with ``multmpl`` (products),
``addtmpl`` (sums) and ``cltmpl`` (closed loops) of LTI arrays, each either *correlated* (the i-th case of
one set with the i-th of the other) or *uncorrelated* (every case of one with every case of the other, the
first set's index running slowest). :func:`multiply`, :func:`add` and :func:`feedback` do the same on
sequences of python-control systems or on :class:`~mechrepro.qft.plants.Templates`; a result that holds
templates is again a :class:`~mechrepro.qft.plants.Templates` at the same design frequencies (evaluable
anywhere, so bounds, verification and design work on it as on any plant set).

:func:`outer_inner` sets up the second stage of the toolbox's outer-inner cascaded design (manual ch. 5,
Example 8; ``qftex8.m``). The loop is ``G1 -> G2 -> P2 -> P1`` with the inner loop closed around ``P2`` and
the outer one around ``P1 P2``. Stage 1 designs a nominal outer loop ``L10 = G1 T20 P10`` (with ``T2 = 1``
for the margins, the loop open for the disturbance spec); stage 2 designs ``G2`` against every
specification of both loops on the same nominal loop ``L20 = P20 G2``, with the outer controller then
extracted as ``G1 = L10 (1 + G2 P20)/(G2 P20 P10)``. Each closed loop is then a bilinear function
``(A + B G2)/(C + D G2)`` of ``G2`` (the manual's formulas, p. 5-13 and 5-14), with

``C = P10 P20 + L10 P1 P2``, ``D = P10 P20 P2 + L10 P1 P2 P20`` (``C + D G2 = P10 P20 (1 + P2 G2)(1 + L1)``),

and the inner stage's templates hold the *equivalent plant* ``D/C``: its nominal is ``P20`` and its closed
loop with ``G2`` has the cascade's characteristic equation, so the usual stability checks of
:func:`~mechrepro.qft.design.design_controller` and :func:`~mechrepro.qft.verification.verify` are those of
the whole cascade (for a minimum-phase ``G2``: its zeros are poles of ``G1``).

References
----------
C. Borghesani, Y. Chait, O. Yaniv (2003), *QFT Frequency Domain Control Design Toolbox, User's Guide*,
Terasoft: ch. 5 Example 8 (outer-inner cascaded design) and ch. 7 (``multmpl``, ``addtmpl``, ``cltmpl``,
``genbnds``); I. Horowitz (1993), *Quantitative Feedback Design Theory (QFT)*, ch. 12 (cascaded loops).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import control
import numpy as np

from .frequency import check_omega, tf_coefficients
from .plants import Templates, _is_frd, _padded_coefficients, plant_set
from .specs import Spec

__all__ = ["CLOSED_LOOPS", "OUTER_INNER_KINDS", "OuterInner", "add", "feedback", "multiply", "outer_inner",
           "pairs"]

# cltmpl's ptype -> (name, which of P, G, H are in the numerator)
CLOSED_LOOPS = {
    1: ("stability", "PGH"), 2: ("sensitivity", ""), 3: ("input_disturbance", "P"), 4: ("control_effort", "G"),
    5: ("control_effort_hardware", "GH"), 6: ("noise", "PG"), 7: ("tracking", "PG"), 8: ("hardware", "H"),
    9: ("input_disturbance_hardware", "PH"),
}


def pairs(n_a: int, n_b: int, *, correlated: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """The case indices that template arithmetic pairs, in the toolbox's order.

    Parameters
    ----------
    n_a, n_b : int
        Numbers of cases of the two sets (>= 1).
    correlated : bool
        True: the i-th case of one set with the i-th of the other (equal sizes, or one set of a single
        case); False: every case of the first with every case of the second, the first index slowest
        (``multmpl(P1, P2, 2)``).

    Returns
    -------
    ia, ib : numpy.ndarray
        Indices into the first and the second set, one entry per case of the result.

    Raises
    ------
    ValueError
        For a size below 1, or correlated sets of different sizes (neither of size 1).

    Examples
    --------
    >>> [x.tolist() for x in pairs(2, 3)]
    [[0, 0, 0, 1, 1, 1], [0, 1, 2, 0, 1, 2]]
    >>> [x.tolist() for x in pairs(3, 1, correlated=True)]
    [[0, 1, 2], [0, 0, 0]]
    """
    n_a, n_b = int(n_a), int(n_b)
    if n_a < 1 or n_b < 1:
        raise ValueError(f"template sets must have at least one case, got {n_a} and {n_b}")
    if not correlated:
        return np.repeat(np.arange(n_a), n_b), np.tile(np.arange(n_b), n_a)
    if n_a != n_b and 1 not in (n_a, n_b):
        raise ValueError(f"correlated sets must have equal sizes (or one a single case), got {n_a} and {n_b}: "
                         "use correlated=False for every pair")
    n = max(n_a, n_b)
    return (np.arange(n) if n_a > 1 else np.zeros(n, int)), (np.arange(n) if n_b > 1 else np.zeros(n, int))


def _systems(x, name: str) -> tuple[list, Templates | None]:
    """The cases of an operand as python-control systems, and the operand when it is a Templates."""
    if isinstance(x, Templates):
        if x.systems is not None:
            systems = list(x.systems)
        elif x.plants_tf is not None:
            systems = list(x.plants_tf)
        else:
            raise ValueError(f"{name}: these templates have no systems to combine (build them with plant_set, or "
                             "with a plant callable that returns transfer functions)")
        return systems, x
    if isinstance(x, control.LTI):
        return [x], None
    if isinstance(x, int | float | np.integer | np.floating):
        return [control.tf([float(x)], [1.0])], None
    if isinstance(x, Sequence) and not isinstance(x, str) and len(x) > 0:
        out = []
        for k, g in enumerate(x):
            if isinstance(g, int | float | np.integer | np.floating):
                g = control.tf([float(g)], [1.0])
            if not isinstance(g, control.LTI):
                raise ValueError(f"{name}[{k}] must be a python-control system or a number, got {type(g).__name__}")
            out.append(g)
        return out, None
    raise ValueError(f"{name} must be Templates, a python-control system, a number or a non-empty sequence of "
                     f"them, got {type(x).__name__}")


def _check(g, name: str) -> None:
    if _is_frd(g):
        if g.ninputs != 1 or g.noutputs != 1:
            raise ValueError(f"{name}: only SISO frequency responses are supported")
    else:
        tf_coefficients(g)


def _result(out: list, operands: list, index: list, delays: np.ndarray | None):
    """A list of systems, or Templates at the first templates operand's frequencies with the paired nominal."""
    tpls = [(t, ix) for t, ix in zip(operands, index, strict=True) if t is not None]
    if not tpls:
        return out
    t0 = tpls[0][0]
    match = np.ones(len(out), bool)
    for t, ix in tpls:
        match &= ix == t.nominal_index
    nominal = int(np.flatnonzero(match)[0]) if match.any() else 0
    return plant_set(out, t0.omega, nominal=nominal, delay=delays)


def _delays(operands: list, index: list, what: str) -> np.ndarray | None:
    tot = None
    for t, ix in zip(operands, index, strict=True):
        if t is not None and t.has_delay:
            if what != "multiply":
                raise ValueError(f"{what} of templates with a time delay is not a rational set with one delay per "
                                 "case: fold the delay into the systems (a Padé approximant) first")
            d = t.delays[ix]
            tot = d if tot is None else tot + d
    return tot


def multiply(a, b, *, correlated: bool = False):
    """Products of two plant sets, the toolbox's ``multmpl``.

    Parameters
    ----------
    a, b : Templates, control LTI, number or sequence of them
        The two sets (one system or number is a set of one case).
    correlated : bool
        Pair the i-th cases (True) or every case with every case, ``a``'s index slowest (False, the
        toolbox's ``FLAG = 2``); see :func:`pairs`.

    Returns
    -------
    list of control LTI or Templates
        ``a_i b_j`` for each pair; Templates (at the frequencies of the first templates operand, nominal
        the pair of nominals, delays added) when an operand is Templates.

    Raises
    ------
    ValueError
        For an operand that is not a set of SISO continuous-time systems, or correlated sets of different sizes.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 7, ``multmpl``.

    Examples
    --------
    >>> s = control.tf("s")
    >>> P = multiply([1 / (s + 1), 1 / (s + 2)], [1.0, 10.0])
    >>> [float(p.dcgain()) for p in P]
    [1.0, 10.0, 0.5, 5.0]
    """
    (sa, ta), (sb, tb) = _systems(a, "a"), _systems(b, "b")
    for g in sa + sb:
        _check(g, "multiply")
    ia, ib = pairs(len(sa), len(sb), correlated=correlated)
    out = [sa[i] * sb[j] for i, j in zip(ia, ib, strict=True)]
    return _result(out, [ta, tb], [ia, ib], _delays([ta, tb], [ia, ib], "multiply"))


def add(a, b, *, correlated: bool = False):
    """Sums of two plant sets, the toolbox's ``addtmpl``.

    Parameters
    ----------
    a, b : Templates, control LTI, number or sequence of them
        The two sets.
    correlated : bool
        As for :func:`multiply`.

    Returns
    -------
    list of control LTI or Templates
        ``a_i + b_j`` for each pair (Templates as for :func:`multiply`; templates with a delay are refused).

    Raises
    ------
    ValueError
        As :func:`multiply`, and for templates with a time delay.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 7, ``addtmpl``.

    Examples
    --------
    >>> s = control.tf("s")
    >>> [float(p.dcgain()) for p in add([1 / (s + 1)], [1.0, 2.0])]
    [2.0, 3.0]
    """
    (sa, ta), (sb, tb) = _systems(a, "a"), _systems(b, "b")
    for g in sa + sb:
        _check(g, "add")
    ia, ib = pairs(len(sa), len(sb), correlated=correlated)
    _delays([ta, tb], [ia, ib], "add")
    out = [sa[i] + sb[j] for i, j in zip(ia, ib, strict=True)]
    return _result(out, [ta, tb], [ia, ib], None)


def _closed_loop(P, G, H, F, num: str, sign: float):
    """``F X/(1 - sign P G H)`` from the factors' polynomials (no spurious orders), or numerically for an FRD."""
    parts = {"P": P, "G": G, "H": H}
    if any(_is_frd(x) for x in (P, G, H, F)):
        L = P * G * H
        X = F
        for k in num:
            X = X * parts[k]
        return X / (1 - sign * L)
    nd = {k: tf_coefficients(v) for k, v in parts.items()}
    n_l = np.polymul(np.polymul(nd["P"][0], nd["G"][0]), nd["H"][0])
    d_l = np.polymul(np.polymul(nd["P"][1], nd["G"][1]), nd["H"][1])
    top = np.array([1.0])
    for k in "PGH":
        top = np.polymul(top, nd[k][0] if k in num else nd[k][1])
    return F * control.tf(top, np.polysub(d_l, sign * n_l))


def feedback(P, G=1.0, H=1.0, *, kind=1, F=1.0, sign: float = -1.0, correlated: bool = False):
    """Closed loops of plant, controller and hardware sets, the toolbox's ``cltmpl``.

    Parameters
    ----------
    P, G, H : Templates, control LTI, number or sequence of them
        Plant, controller and loop hardware (sets, or one case each).
    kind : int or str
        The closed loop, the toolbox's ptype or its name (:data:`CLOSED_LOOPS`): 1 ``"stability"``
        ``P G H/(1 - sign P G H)``, 2 ``"sensitivity"`` ``1/(...)``, 3 ``"input_disturbance"`` ``P/(...)``,
        4 ``"control_effort"`` ``G/(...)``, 5 ``G H/(...)``, 6 ``"noise"`` and 7 ``"tracking"`` ``P G/(...)``,
        8 ``H/(...)``, 9 ``P H/(...)``; all multiplied by ``F``.
    F : control LTI or number
        Prefilter (one system, not a set).
    sign : float
        Feedback sign, -1 (negative feedback) or +1.
    correlated : bool
        Pair the i-th cases of all sets (True), or every plant with every controller with every hardware
        case, ``P``'s index slowest (False).

    Returns
    -------
    list of control LTI or Templates
        One closed loop per combination, built from the factors' numerators and denominators (the order is
        the sum of the factors' orders, nothing cancelled); Templates when an operand is Templates (without
        a delay).

    Raises
    ------
    ValueError
        For an unknown kind, a sign other than -1 or +1, a set ``F``, or operands as :func:`multiply` refuses.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 7, ``cltmpl``.

    Examples
    --------
    >>> s = control.tf("s")
    >>> T = feedback([1 / s, 2 / s], 1.0)
    >>> [complex(t(0)) for t in T]   # unity DC gain with an integrator in the loop
    [(1+0j), (1+0j)]
    >>> feedback([1 / s], 2.0, kind="sensitivity")[0].poles().tolist()
    [(-2+0j)]
    """
    names = {v[0]: k for k, v in CLOSED_LOOPS.items()}
    ptype = names.get(kind, kind) if isinstance(kind, str) else kind
    if ptype not in CLOSED_LOOPS:
        raise ValueError(f"kind must be a ptype 1-9 or one of {sorted(names)}, got {kind!r}")
    if sign not in (-1, 1, -1.0, 1.0):
        raise ValueError(f"sign must be -1 (negative feedback) or +1, got {sign!r}")
    if isinstance(F, Sequence | Templates):
        raise ValueError("F must be one system or a number, not a set (as in the toolbox's cltmpl)")
    Fs = _systems(F, "F")[0][0]
    (sp, tp), (sg, tg), (sh, th) = _systems(P, "P"), _systems(G, "G"), _systems(H, "H")
    for g in sp + sg + sh + [Fs]:
        _check(g, "feedback")
    if correlated:
        sizes = {len(sp), len(sg), len(sh)} - {1}
        if len(sizes) > 1:
            raise ValueError(f"correlated sets must have equal sizes (or one case), got {len(sp)}, {len(sg)}, "
                             f"{len(sh)}")
        n = max(len(sp), len(sg), len(sh))
        ip, ig, ih = (np.arange(n) if len(x) > 1 else np.zeros(n, int) for x in (sp, sg, sh))
    else:
        ip, rest = pairs(len(sp), len(sg) * len(sh))
        ig, ih = rest // len(sh), rest % len(sh)
    _delays([tp, tg, th], [ip, ig, ih], "feedback")
    num = CLOSED_LOOPS[ptype][1]
    out = [_closed_loop(sp[i], sg[j], sh[k], Fs, num, float(sign)) for i, j, k in zip(ip, ig, ih, strict=True)]
    return _result(out, [tp, tg, th], [ip, ig, ih], None)


# ----------------------------------------------------------------------------- outer-inner cascade

OUTER_INNER_KINDS = {
    "inner_margins": "|P2 G2/(1 + P2 G2)|",
    "outer_margins": "|L1/(1 + L1)|",
    "output_disturbance": "|Y/D| = |1/(1 + L1)|",
    "input_disturbance": "|Y/V| = |P1 P2/((1 + P2 G2)(1 + L1))|",
    "outer_controller": "|G1| = |L10 (1 + P20 G2)/(P10 P20 G2)|",
}


def _poly_tf(num, den) -> control.TransferFunction:
    num, den = np.trim_zeros(np.atleast_1d(num), "f"), np.trim_zeros(np.atleast_1d(den), "f")
    scale = den[0]
    return control.tf(num / scale, den / scale)


@dataclass(frozen=True, eq=False)
class OuterInner:
    """The inner stage of an outer-inner cascaded design: built by :func:`outer_inner`.

    Parameters
    ----------
    templates : Templates
        The equivalent inner plants ``D_i/C_i`` (nominal ``P20``) at the design frequencies: the loop of
        ``G2`` that bounds, design and verification use.
    outer, inner : Templates
        The outer plants ``P1`` and inner plants ``P2`` of each case (paired as ``templates``).
    L10 : control.TransferFunction
        The nominal outer loop of stage 1.
    P10, P20 : control.TransferFunction
        The nominal outer and inner plants.
    """

    templates: Templates
    outer: Templates
    inner: Templates
    L10: control.TransferFunction
    P10: control.TransferFunction
    P20: control.TransferFunction

    def coefficients(self, kind: str, omega: float) -> tuple:
        """``(A, B, C, D)`` (n_p,) of a closed loop ``(A + B G2)/(C + D G2)`` at one frequency.

        Parameters
        ----------
        kind : str
            One of :data:`OUTER_INNER_KINDS`.
        omega : float or array_like
            Frequency [rad/s], or a 1-D array of them.

        Returns
        -------
        tuple of numpy.ndarray
            The four coefficient arrays, one entry per case (manual ch. 5, Example 8, p. 5-13 and 5-14);
            (n_w, n_p) for an array ``omega``.

        Raises
        ------
        ValueError
            For an unknown kind or a bad frequency.
        """
        if kind not in OUTER_INNER_KINDS:
            raise ValueError(f"kind must be one of {sorted(OUTER_INNER_KINDS)}, got {kind!r}")
        w = np.asarray(omega, float)
        if w.ndim > 1 or not np.all(np.isfinite(w) & (w > 0)):
            raise ValueError(f"omega must be a positive finite frequency (or a 1-D array of them) in rad/s, got "
                             f"{omega!r}")
        P1, P2, L10, P10, P20 = self._values(w)
        one = np.ones_like(P2)
        if kind == "inner_margins":
            return 0 * one, P2, one, P2
        if kind == "outer_controller":  # the extracted outer controller's gain, the same for every case
            return L10 * one, L10 * P20 * one, 0 * one, P10 * P20 * one
        C = P10 * P20 + L10 * P1 * P2
        D = P10 * P20 * P2 + L10 * P1 * P2 * P20
        if kind == "outer_margins":
            A, B = L10 * P1 * P2, L10 * P1 * P2 * P20
        elif kind == "output_disturbance":
            A, B = P10 * P20 * np.ones_like(P2), P10 * P20 * P2
        else:
            A, B = P10 * P20 * P1 * P2, np.zeros_like(P2)
        return A, B, C, D

    def _values(self, w) -> tuple:
        """``P1, P2`` (n_p,) and ``L10, P10, P20`` at ``s = jω`` (a scalar ω; for a 1-D ω the cases' arrays are
        (n_w, n_p) and the nominal ones (n_w, 1)): Horner's rule on cached coefficients."""
        cache = self.__dict__.get("_cache")
        if cache is None:
            cache = {name: _padded_coefficients(getattr(self, name).systems) for name in ("outer", "inner")}
            cache.update({name: tuple(c[None, :] for c in tf_coefficients(getattr(self, name)))
                          for name in ("L10", "P10", "P20")})
            object.__setattr__(self, "_cache", cache)
        s = 1j * np.asarray(w, float)[..., None]

        def rows(num, den):
            yn = np.zeros(s.shape[:-1] + (num.shape[0],), complex)
            for col in num.T:
                yn = yn * s + col
            yd = np.zeros(s.shape[:-1] + (den.shape[0],), complex)
            for col in den.T:
                yd = yd * s + col
            return yn / yd

        return tuple(rows(*cache[name]) for name in ("outer", "inner", "L10", "P10", "P20"))

    def spec(self, kind: str, weight, *, band=None, plant_weights=None) -> Spec:
        """A general-form specification of the cascade on the inner loop's nominal ``P20 G2``.

        Parameters
        ----------
        kind : str
            One of :data:`OUTER_INNER_KINDS`.
        weight : float, callable or control LTI
            The bound ``|(A + B G2)/(C + D G2)| <= weight(ω)`` (linear).
        band : tuple of float, optional
            ``(lo, hi)`` rad/s where it applies (default all frequencies).
        plant_weights : array_like, optional
            Per-case factors of the weight (:class:`~mechrepro.qft.specs.Spec`).

        Returns
        -------
        Spec
            ``Spec("general", weight, coefficients=...)``, for :func:`~mechrepro.qft.bounds.spec_bound`,
            :func:`~mechrepro.qft.design.design_controller` and :func:`~mechrepro.qft.verification.verify`
            with :attr:`templates`.

        Raises
        ------
        ValueError
            For an unknown kind, and as :class:`~mechrepro.qft.specs.Spec`.

        Examples
        --------
        >>> pb = __import__("mechrepro.qft", fromlist=["qftex8_inner"]).qftex8_inner()
        >>> cascade = pb.published["cascade"]
        >>> cascade.spec("outer_margins", 1.2).kind
        'general'
        """
        if kind not in OUTER_INNER_KINDS:
            raise ValueError(f"kind must be one of {sorted(OUTER_INNER_KINDS)}, got {kind!r}")

        def coefficients(P, w, kind=kind):
            return self.coefficients(kind, w)

        coefficients.vectorised = True  # verify may pass all its frequencies at once

        return Spec("general", weight, band=band, plant_weights=plant_weights, coefficients=coefficients,
                    label=f"{kind} {OUTER_INNER_KINDS[kind]} (dB)")

    def outer_controller(self, G2) -> control.TransferFunction:
        """The outer controller of the cascade, ``G1 = L10 (1 + G2 P20)/(G2 P20 P10)`` (manual p. 5-14).

        Parameters
        ----------
        G2 : control.TransferFunction
            The inner controller.

        Returns
        -------
        control.TransferFunction
            ``G1``, its common factors cancelled (``control.minreal``, tolerance 1e-6).

        Raises
        ------
        ValueError
            If ``G2`` is not SISO continuous-time.
        """
        n2, d2 = tf_coefficients(G2)
        nl, dl = tf_coefficients(self.L10)
        n10, d10 = tf_coefficients(self.P10)
        n20, d20 = tf_coefficients(self.P20)
        num = np.polymul(np.polymul(nl, np.polyadd(np.polymul(d2, d20), np.polymul(n2, n20))), d10)
        den = np.polymul(np.polymul(dl, np.polymul(n2, n20)), n10)
        return control.minreal(_poly_tf(num, den), tol=1e-6, verbose=False)

    def characteristic_roots(self, G2) -> list:
        """Closed-loop poles of the whole cascade for every case, from its characteristic polynomial.

        ``(1 + P2 G2)(1 + G1 P1 T2)`` times every open-loop denominator, with ``G1`` of
        :meth:`outer_controller`: ``d1 d2 dP1 dP2 + n2 nP2 d1 dP1 + n1 n2 nP1 nP2``.

        Parameters
        ----------
        G2 : control.TransferFunction
            The inner controller.

        Returns
        -------
        list of numpy.ndarray
            The roots of each case [rad/s], complex.

        Raises
        ------
        ValueError
            If ``G2`` is not SISO continuous-time, or the plants are not rational.
        """
        n2, d2 = tf_coefficients(G2)
        n1, d1 = tf_coefficients(self.outer_controller(G2))
        out = []
        for p1, p2 in zip(self.outer.systems, self.inner.systems, strict=True):
            if _is_frd(p1) or _is_frd(p2):
                raise ValueError("the cascade's characteristic roots need rational plants")
            a1, b1 = tf_coefficients(p1)
            a2, b2 = tf_coefficients(p2)
            poly = np.polyadd(np.polyadd(np.polymul(np.polymul(d1, d2), np.polymul(b1, b2)),
                                         np.polymul(np.polymul(n2, a2), np.polymul(d1, b1))),
                              np.polymul(np.polymul(n1, n2), np.polymul(a1, a2)))
            out.append(np.roots(np.trim_zeros(poly, "f")))
        return out

    def stable(self, G2) -> np.ndarray:
        """(n_p,) True where the whole cascade is closed-loop stable (every root in the open left half-plane).

        Parameters
        ----------
        G2 : control.TransferFunction
            The inner controller.

        Returns
        -------
        numpy.ndarray
            Booleans, one per case.
        """
        return np.array([bool(np.all(r.real < 0)) for r in self.characteristic_roots(G2)])


def outer_inner(outer, inner, L10, omega, *, nominal: tuple[int, int] = (0, 0),
                correlated: bool = False) -> OuterInner:
    """The inner stage of an outer-inner cascaded design (the toolbox's ``qftex8``, second stage).

    Parameters
    ----------
    outer : sequence of control.TransferFunction
        The outer plants ``P1`` (rational, SISO, continuous time).
    inner : sequence of control.TransferFunction
        The inner plants ``P2``.
    L10 : control.TransferFunction
        The nominal outer loop designed in stage 1, ``L10 = G1 T20 P10`` (the toolbox demo's ``C10 P10``).
    omega : array_like
        Design frequencies [rad/s].
    nominal : tuple of int
        Indices of the nominal ``P10`` in ``outer`` and ``P20`` in ``inner``.
    correlated : bool
        Pair the plants case by case (True) or every outer with every inner plant (False, as the demo's
        ``multmpl(P1, P2, 2)``), the outer index slowest.

    Returns
    -------
    OuterInner
        The equivalent inner plants as templates, and :meth:`OuterInner.spec` for the specifications of both
        loops in general form.

    Raises
    ------
    ValueError
        For plants that are not rational SISO continuous-time systems, a bad nominal, a bad ``L10`` or bad
        frequencies.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 5 Example 8 (p. 5-12 to 5-14).

    Examples
    --------
    >>> s = control.tf("s")
    >>> P1 = [1 / ((s + 1) * (s + 20)), 1 / ((s + 5) * (s + 30))]
    >>> c = outer_inner(P1, [1.0, 10.0], 50 / (s + 10) * P1[0], [1.0, 10.0])
    >>> c.templates.n_plants, complex(c.templates.nominal[0])   # the nominal equivalent plant is P20
    (4, (1+0j))
    """
    p1, _ = _systems(outer, "outer")
    p2, _ = _systems(inner, "inner")
    for g in p1 + p2:
        if _is_frd(g):
            raise ValueError("outer_inner needs rational plants (the cascade's stability is checked from them)")
        tf_coefficients(g)
    p1 = [g if isinstance(g, control.TransferFunction) else control.tf(g) for g in p1]
    p2 = [g if isinstance(g, control.TransferFunction) else control.tf(g) for g in p2]
    if not isinstance(L10, control.LTI):
        raise ValueError(f"L10 must be a python-control system (the nominal outer loop), got {type(L10).__name__}")
    nl, dl = tf_coefficients(L10)
    if not np.any(nl):
        raise ValueError("L10 is zero: the nominal outer loop of stage 1 is needed")
    i1, i2 = (int(x) for x in nominal)
    if not (0 <= i1 < len(p1) and 0 <= i2 < len(p2)):
        raise ValueError(f"nominal must index outer (0..{len(p1) - 1}) and inner (0..{len(p2) - 1}), got {nominal!r}")
    w = check_omega(omega)
    ia, ib = pairs(len(p1), len(p2), correlated=correlated)
    n10, d10 = tf_coefficients(p1[i1])
    n20, d20 = tf_coefficients(p2[i2])
    eq = []
    for i, j in zip(ia, ib, strict=True):
        a1, b1 = tf_coefficients(p1[i])
        a2, b2 = tf_coefficients(p2[j])
        # C and D over the common denominator d10 d20 dl dP1 dP2 (P20 = n20/d20, P10 = n10/d10, L10 = nl/dl)
        c = np.polyadd(np.polymul(np.polymul(n10, n20), np.polymul(dl, np.polymul(b1, b2))),
                       np.polymul(np.polymul(nl, np.polymul(a1, a2)), np.polymul(d10, d20)))
        d = np.polymul(a2, np.polyadd(np.polymul(np.polymul(n10, n20), np.polymul(dl, b1)),
                                      np.polymul(np.polymul(nl, a1), np.polymul(n20, d10))))
        eq.append(_poly_tf(d, c))
    k0 = int(np.flatnonzero((ia == i1) & (ib == i2))[0])
    return OuterInner(templates=plant_set(eq, w, nominal=k0),
                      outer=plant_set([p1[i] for i in ia], w, nominal=k0),
                      inner=plant_set([p2[j] for j in ib], w, nominal=k0),
                      L10=control.tf(L10) if not isinstance(L10, control.TransferFunction) else L10,
                      P10=p1[i1], P20=p2[i2])
