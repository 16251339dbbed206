"""Tool paths for single point incremental forming of a frustum of a cone.

The part of the case study of the tool-path paper (SV-JME 64 (2018) 10,
Sec. 3, Fig. 6): a cone frustum of wall angle φ (between the wall and the
sheet plane), height H, formed from the top contour down in layers of
step-down Δz. The generators write G-code the way a CAM system does, so the
same interpreter (:mod:`mechrepro.toolpath.gcode`) converts them:

- ``contour``: one closed contour per layer (a G2 full circle, or its chords
  as G1 moves when ``arcs=False``, which is what CATIA writes), joined by a
  straight step down-and-in of Δz;
- ``spiral``: one continuous descending spiral whose depth grows by Δz per
  revolution and whose radius follows the wall, as G1 points.

Coordinates are those of the tool tip on the nominal wall (mm): the
contour of layer k lies at depth ``z_k = -k Δz`` on radius
``r_k = R_top - k Δz / tan φ``. Tool radius offsets are left to the FEM
model (the paper prints no tool dimension).
"""

from __future__ import annotations

import math

import numpy as np

from ..validation import positive
from .gcode import arc_segments

__all__ = ["frustum_gcode", "frustum_layers", "layer_radii"]


def frustum_layers(wall_angle_deg: float, height: float, step_down: float, top_radius: float) -> int:
    """Check the geometry of a frustum and return its number of layers ``H / Δz``.

    Parameters
    ----------
    wall_angle_deg : float
        Wall angle φ from the sheet plane [deg], 0 < φ < 90.
    height : float
        Part height H [mm], a whole number of step-downs.
    step_down : float
        Step-down Δz [mm], at most H.
    top_radius : float
        Radius of the top contour [mm]; the cone must not close above the depth H.

    Returns
    -------
    int
        The number of layers.

    Raises
    ------
    ValueError
        Naming the input: a non-number, a non-positive value, a wall angle of 90 degrees or more,
        a step-down above the height, a height that is not a whole number of step-downs, or a cone
        that closes before the depth H.

    Examples
    --------
    >>> frustum_layers(30.0, 12.0, 2.0, 40.0)
    6
    """
    for name, v in (("wall angle", wall_angle_deg), ("height", height), ("step down", step_down),
                    ("top radius", top_radius)):
        _number(name, v)
    if not wall_angle_deg < 90:
        raise ValueError(f"the wall angle must be below 90 degrees, got {wall_angle_deg!r}")
    if step_down > height:
        raise ValueError(f"the step down ({step_down} mm) exceeds the height ({height} mm)")
    layers = height / step_down
    n = round(layers)
    if abs(layers - n) > 1e-9 * max(1.0, layers):
        raise ValueError(f"the height {height} mm is not a whole number of step downs of {step_down} mm")
    bottom = top_radius - height / math.tan(math.radians(wall_angle_deg))
    if bottom <= 0:
        raise ValueError(f"the cone closes before the depth {height} mm: the top radius {top_radius} mm is too small "
                         f"for a {wall_angle_deg} degree wall")
    return n


def _number(name, v):
    if not isinstance(v, int | float | np.integer | np.floating) or isinstance(v, bool):
        raise ValueError(f"the {name} must be a positive number, got {v!r}")
    positive(f"the {name}", v)


def _check(wall_angle_deg, height, step_down, top_radius, feed):
    _number("feed", feed)
    return frustum_layers(wall_angle_deg, height, step_down, top_radius)


def layer_radii(wall_angle_deg: float, height: float, step_down: float, top_radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Depths and radii of the layers of a frustum, k = 1..H/Δz (Sec. 3 and Fig. 6 of the paper).

    Parameters
    ----------
    wall_angle_deg : float
        Wall angle φ from the sheet plane [deg], 0 < φ < 90.
    height : float
        Part height H [mm], a whole number of step-downs.
    step_down : float
        Step-down Δz [mm].
    top_radius : float
        Radius of the top contour [mm].

    Returns
    -------
    z, r : numpy.ndarray
        Depths ``z_k = -k Δz`` [mm, negative] and radii ``r_k = R_top - k Δz / tan φ`` [mm].

    Raises
    ------
    ValueError
        For a geometry :func:`frustum_layers` rejects (naming the input).

    Examples
    --------
    >>> z, r = layer_radii(45, 2, 1, 10)
    >>> z.tolist(), r.round(6).tolist()
    ([-1.0, -2.0], [9.0, 8.0])
    """
    n = _check(wall_angle_deg, height, step_down, top_radius, 1.0)
    depth = step_down * np.arange(1, n + 1, dtype=float)
    return -depth, top_radius - depth / math.tan(math.radians(wall_angle_deg))


def _f(v: float) -> str:
    s = f"{v:.4f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def frustum_gcode(wall_angle_deg: float, height: float, step_down: float, top_radius: float, *, feed: float = 1000.0,
                  strategy: str = "contour", arcs: bool = True, chord_tol: float = 0.01, safe_z: float = 5.0) -> str:
    """G-code for forming a cone frustum (see the module docstring; the paper's Sec. 3, Fig. 6).

    Parameters
    ----------
    wall_angle_deg : float
        Wall angle φ from the sheet plane [deg], 0 < φ < 90.
    height, step_down, top_radius : float
        Part height H, step-down Δz and radius of the top contour [mm]; H
        must be a whole number of step-downs and the cone must not close.
    feed : float
        Forming feed [mm/min].
    strategy : {'contour', 'spiral'}
        Layer by layer contours joined by step-downs, or one descending spiral.
    arcs : bool
        Contour strategy only: full circles as G2 (True) or as G1 chords.
    chord_tol : float
        Chord tolerance of G1 approximations [mm].
    safe_z : float
        Height of the approach and retract moves above the sheet [mm].

    Returns
    -------
    str
        The program (G21, G90, G17, G94), ending in M30.

    Raises
    ------
    ValueError
        For a geometry :func:`frustum_layers` rejects, a feed that is not a positive number, or an unknown
        ``strategy``.

    Examples
    --------
    >>> print(frustum_gcode(45, 1, 1, 10).splitlines()[4:6])
    ['X9 Z-1', 'G2 X9 Y0 I-9 J0']
    """
    n = _check(wall_angle_deg, height, step_down, top_radius, feed)
    if strategy not in ("contour", "spiral"):
        raise ValueError(f"strategy must be 'contour' or 'spiral', got {strategy!r}")
    cot = 1.0 / math.tan(math.radians(wall_angle_deg))
    out = [f"(frustum of a cone: wall angle {wall_angle_deg:g} deg, height {height:g} mm, "
           f"step down {step_down:g} mm, top radius {top_radius:g} mm, {strategy})",
           "G90 G21 G17 G94", f"G0 X{_f(top_radius)} Y0 Z{_f(safe_z)}", f"G1 Z0 F{_f(feed)}"]
    if strategy == "contour":
        z, r = layer_radii(wall_angle_deg, height, step_down, top_radius)
        for zk, rk in zip(z.tolist(), r.tolist(), strict=True):
            out.append(f"X{_f(rk)} Z{_f(zk)}")
            if arcs:
                out.append(f"G2 X{_f(rk)} Y0 I{_f(-rk)} J0")
                out.append("G1")
            else:
                k = arc_segments(rk, 2 * math.pi, chord_tol)
                theta = -2 * math.pi * np.arange(1, k + 1) / k  # clockwise, like G2
                out.extend(f"X{_f(rk * math.cos(th))} Y{_f(rk * math.sin(th))}" for th in theta[:-1].tolist())
                out.append(f"X{_f(rk)} Y0")
    else:
        for k in range(n):
            r_top = top_radius - k * step_down * cot
            m = arc_segments(r_top, 2 * math.pi, chord_tol)
            frac = np.arange(1, m + 1) / m
            depth = (k + frac) * step_down
            radius = top_radius - depth * cot
            theta = -2 * math.pi * frac
            out.extend(f"X{_f(rr * math.cos(th))} Y{_f(rr * math.sin(th))} Z{_f(-d)}"
                       for rr, th, d in zip(radius.tolist(), theta.tolist(), depth.tolist(), strict=True))
    out += [f"G0 Z{_f(safe_z)}", "M30"]
    return "\n".join(out) + "\n"
