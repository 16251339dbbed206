"""Writers of a :class:`~mechrepro.toolpath.gcode.ToolPath` for FEM programs.

- :func:`to_apdl`: the four ANSYS APDL arrays of the paper's Fig. 5, ``UUX``,
  ``UUY``, ``UUZ`` (coordinates, mm) and ``TTIME`` (s), each dimensioned with
  ``*DIM,Name,ARRAY,n,1,1`` and set point by point with
  ``*SET,Name(i,1,1),value``. APDL separates fields with commas, so numbers
  are always written with a decimal point: Python's ``format`` ignores the
  locale (the paper's Fig. 3 shows times like ``59,252``, which APDL would
  read as two fields).
- :func:`to_lsdyna`: LS-DYNA keyword input: one ``*DEFINE_CURVE`` per axis
  (abscissa time, ordinate the tool's displacement from its first point) and
  a ``*BOUNDARY_PRESCRIBED_MOTION_RIGID`` card per axis (VAD = 2,
  displacement) for the rigid tool part.
- :func:`to_csv`: one row per point (with the extruder position when recorded).

Numbers are formatted by compiled code, digit for digit as Python's
``format`` writes them (about 10^7 values per second).

:func:`write` writes any of them atomically: the output file appears only
when the whole text is ready.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

from .gcode import KIND_NAMES, ToolPath

__all__ = ["FORMATS", "render", "to_apdl", "to_csv", "to_lsdyna", "write"]

FORMATS = ("apdl", "lsdyna", "csv")


def _fixed(values: np.ndarray, digits: int) -> tuple[np.ndarray, np.ndarray]:
    """``values`` as fixed-point integers ``q = value * 10**digits``, rounded as Python's ``format`` rounds,
    and the sign bit of each value (Python writes ``-0.000000`` for small negatives)."""
    v = np.asarray(values, float)
    qf = v * 10.0 ** digits
    if not np.all(np.abs(qf) < 9e18):
        raise ValueError(f"a value is not finite or too large to write with {digits} decimals: "
                         f"{v[~(np.abs(qf) < 9e18)][0]!r}")
    q = np.rint(qf)
    # near a tie, or beyond the exact range of the product: Python's correctly rounded format decides
    hard = (np.abs(qf - np.floor(qf) - 0.5) < 1e-6 + 4 * np.spacing(qf)) | (np.abs(qf) > 2.0 ** 52)
    q = np.abs(q).astype(np.int64)
    for k in np.flatnonzero(hard).tolist():
        q[k] = abs(int(f"{v[k]:.{digits}f}".replace(".", "")))
    return q, np.signbit(v)


def _line_bytes(prefix: str, mid: str, values: np.ndarray, digits: int, *, index: bool = True) -> bytes:
    """``prefix + i + mid + value`` for i = 1..n (or the values alone), one line each, with ``digits`` decimals."""
    from ._engine import format_lines

    q, neg = _fixed(values, digits)
    out = format_lines(np.frombuffer(prefix.encode(), np.uint8), index, np.frombuffer(mid.encode(), np.uint8), q,
                       neg, digits)
    return memoryview(out)


def _lines(prefix: str, mid: str, values: np.ndarray, digits: int, *, index: bool = True) -> str:
    return bytes(_line_bytes(prefix, mid, values, digits, index=index)).decode("ascii")


def _fmt(values: np.ndarray, digits: int) -> list[str]:
    """The values with ``digits`` decimals, as ``f"{v:.{digits}f}"`` writes them."""
    return _lines("", "", values, digits, index=False).split("\n")[:-1]


def to_apdl(path: ToolPath, *, digits: int = 6, names=("UUX", "UUY", "UUZ", "TTIME")) -> str:
    """The APDL input of the paper's Fig. 5 (a)-(d) as text.

    Parameters
    ----------
    path : ToolPath
        The tool path (mm, s).
    digits : int
        Decimals written for mm and s.
    names : tuple of 4 str
        Array names for X, Y, Z [mm] and time [s] (the paper's by default).

    Returns
    -------
    str
        ``*DIM`` and ``*SET`` commands, one point per ``*SET``, decimal points whatever the locale.

    Raises
    ------
    ValueError
        For an empty path, ``digits`` that is not a whole number from 0 to 12, ``names`` that are not four,
        or a value that is not finite or too large for ``digits`` decimals.

    References
    ----------
    Fig. 5 of the tool-path paper of SV-JME 64 (2018) 10.

    Examples
    --------
    >>> from mechrepro.toolpath import parse_gcode
    >>> p = parse_gcode("G1 X1.5 Y0 Z0 F600\\nX3", warn=False)
    >>> to_apdl(p).splitlines()[2:5]
    ['*DIM,UUX,ARRAY,2,1,1', '*SET,UUX(1,1,1),1.500000', '*SET,UUX(2,1,1),3.000000']
    """
    return b"".join(_apdl_chunks(path, digits=digits, names=names)).decode("ascii")


def _apdl_chunks(path: ToolPath, *, digits: int = 6, names=("UUX", "UUY", "UUZ", "TTIME")) -> bytes:
    n = len(path)
    if n == 0:
        raise ValueError("empty tool path")
    if not (isinstance(digits, int) and 0 <= digits <= 12):
        raise ValueError(f"digits must be a whole number from 0 to 12, got {digits!r}")
    if len(names) != 4:
        raise ValueError(f"names must name four arrays (X, Y, Z, time), got {names!r}")
    out = [f"! tool path from {path.source}: {n} points, {path.length:.6f} mm, {path.duration:.6f} s\n"
           "! coordinates in mm, time in s (written by mechrepro.toolpath)\n".encode("ascii", errors="replace")]
    for name, values in zip(names, (path.x, path.y, path.z, path.t), strict=True):
        out.append(f"*DIM,{name},ARRAY,{n},1,1\n".encode("ascii"))
        out.append(_line_bytes(f"*SET,{name}(", ",1,1),", values, digits))
    return out


def _field10(v) -> str:
    s = str(v)
    if len(s) > 10:
        raise ValueError(f"{s!r} does not fit a 10-character field")
    return s.rjust(10)


def _field20(v: float) -> str:
    return f"{v:20.10e}"


def to_lsdyna(path: ToolPath, *, pid: int = 1, first_lcid: int = 1) -> str:
    """LS-DYNA keyword input (fixed format) that drives the rigid part ``pid``.

    Three curves ``first_lcid .. first_lcid + 2`` give the displacement of the
    tool from its first point along X, Y and Z [mm] against time [s]; three
    ``*BOUNDARY_PRESCRIBED_MOTION_RIGID`` cards (DOF 1, 2, 3; VAD 2 =
    displacement) apply them. The tool must be meshed at the first point,
    which the header comment gives.

    Parameters
    ----------
    path : ToolPath
        The tool path (mm, s); times must increase strictly.
    pid : int
        Part id of the rigid tool.
    first_lcid : int
        Load-curve id of the X curve.

    Returns
    -------
    str
        The keyword file.

    Raises
    ------
    ValueError
        For a path of fewer than two points, times that do not increase strictly, or an id that does not fit
        a 10-character field.

    Examples
    --------
    >>> from mechrepro.toolpath import parse_gcode
    >>> text = to_lsdyna(parse_gcode("G1 X1.5 Y0 Z0 F600\\nX3", warn=False))
    >>> text.splitlines()[8:10]
    ['    0.0000000000e+00    0.0000000000e+00', '    1.5000000000e-01    1.5000000000e+00']
    """
    n = len(path)
    if n < 2:
        raise ValueError("LS-DYNA curves need at least two points")
    if not np.all(np.diff(path.t) > 0):
        raise ValueError("the times must increase strictly for *DEFINE_CURVE")
    x0, y0, z0 = path.x[0], path.y[0], path.z[0]
    out = ["*KEYWORD",
           f"$ tool path from {path.source}: {n} points, {path.length:.6f} mm, {path.duration:.6f} s",
           f"$ mesh the tool (part {pid}) at X {x0:.6f} Y {y0:.6f} Z {z0:.6f} mm; units mm, s"]
    for k, (axis, values, origin) in enumerate(zip("XYZ", (path.x, path.y, path.z), (x0, y0, z0), strict=True)):
        out += ["*DEFINE_CURVE_TITLE", f"tool displacement {axis}",
                "$#    lcid      sidr       sfa       sfo      offa      offo    dattyp",
                "".join(_field10(v) for v in (first_lcid + k, 0, "1.0", "1.0", "0.0", "0.0", 0)),
                "$#                a1                  o1"]
        out.extend(_field20(t) + _field20(d) for t, d in zip(path.t.tolist(), (values - origin).tolist(), strict=True))
    out.append("*BOUNDARY_PRESCRIBED_MOTION_RIGID")
    out.append("$#     pid       dof       vad      lcid        sf       vid     death     birth")
    for k in range(3):
        out.append("".join(_field10(v) for v in (pid, k + 1, 2, first_lcid + k, "1.0", 0, "1.0e+28", "0.0")))
    out.append("*END")
    return "\n".join(out) + "\n"


def to_csv(path: ToolPath, *, digits: int = 6) -> str:
    """One row per point: index, x_mm, y_mm, z_mm, t_s, line, kind (and e_mm when the path records extrusion).

    Parameters
    ----------
    path : ToolPath
        The tool path (mm, s).
    digits : int
        Decimals written for mm and s.

    Returns
    -------
    str
        CSV text with a header row.

    Raises
    ------
    ValueError
        For a value that is not finite or too large to write with ``digits`` decimals.

    Examples
    --------
    >>> from mechrepro.toolpath import parse_gcode
    >>> print(to_csv(parse_gcode("G1 X1.5 Y0 Z0 F600\\nX3", warn=False), digits=2), end="")
    index,x_mm,y_mm,z_mm,t_s,line,kind
    1,1.50,0.00,0.00,0.00,1,start
    2,3.00,0.00,0.00,0.15,2,feed
    """
    extra = path.e is not None
    out = ["index,x_mm,y_mm,z_mm,t_s,line,kind" + (",e_mm" if extra else "")]
    arrays = (path.x, path.y, path.z, path.t) + ((path.e,) if extra else ())
    cols = [_fmt(v, digits) for v in arrays]
    kinds = [KIND_NAMES[k] for k in path.kind.tolist()]
    if extra:
        for i, (x, y, z, t, e, ln, kd) in enumerate(zip(*cols, path.line.tolist(), kinds, strict=True), start=1):
            out.append(f"{i},{x},{y},{z},{t},{ln},{kd},{e}")
    else:
        for i, (x, y, z, t, ln, kd) in enumerate(zip(*cols, path.line.tolist(), kinds, strict=True), start=1):
            out.append(f"{i},{x},{y},{z},{t},{ln},{kd}")
    return "\n".join(out) + "\n"


def render(path: ToolPath, fmt: str, **options) -> str:
    """The text of ``path`` in format ``fmt``.

    Parameters
    ----------
    path : ToolPath
        The tool path.
    fmt : str
        One of :data:`FORMATS`.
    **options : dict
        Keyword options of the writer (e.g. ``digits``; see :func:`to_apdl`, :func:`to_lsdyna`, :func:`to_csv`).

    Returns
    -------
    str
        The text the writer returns.

    Raises
    ------
    ValueError
        For an unknown ``fmt``, or input the writer rejects.

    Examples
    --------
    >>> from mechrepro.toolpath import parse_gcode
    >>> render(parse_gcode("G1 X1 Y0 Z0 F600\\nX2", warn=False), "csv", digits=1).splitlines()[2]
    '2,2.0,0.0,0.0,0.1,2,feed'
    """
    if fmt == "apdl":
        return to_apdl(path, **options)
    if fmt == "lsdyna":
        return to_lsdyna(path, **options)
    if fmt == "csv":
        return to_csv(path, **options)
    raise ValueError(f"unknown format {fmt!r}: choose one of {', '.join(FORMATS)}")


def write(path: ToolPath, output: str | Path, fmt: str, **options) -> Path:
    """Write ``path`` to ``output`` in format ``fmt``, atomically (no partial file on error).

    Parameters
    ----------
    path : ToolPath
        The tool path.
    output : str or Path
        File to write; it appears only when the whole text is written.
    fmt : str
        One of :data:`FORMATS`.
    **options : dict
        Keyword options of the writer (see :func:`render`).

    Returns
    -------
    Path
        ``output``.

    Raises
    ------
    ValueError
        For an unknown ``fmt`` or input the writer rejects (no file is left behind).
    OSError
        When the file cannot be written.

    Examples
    --------
    >>> import tempfile
    >>> from mechrepro.toolpath import parse_gcode
    >>> with tempfile.TemporaryDirectory() as d:
    ...     out = write(parse_gcode("G1 X1 Y0 Z0 F600\\nX2", warn=False), Path(d) / "path.csv", "csv")
    ...     out.read_text().count("\\n")
    3
    """
    chunks = (_apdl_chunks(path, **options) if fmt == "apdl"
              else [render(path, fmt, **options).encode("ascii", "replace")])
    output = Path(output)
    fd, tmp = tempfile.mkstemp(dir=output.parent if str(output.parent) else ".", prefix=f".{output.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            for chunk in chunks:
                f.write(chunk)
        os.replace(tmp, output)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return output
