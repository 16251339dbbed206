"""Input checks shared by the model modules: each returns the checked value and raises
``ValueError`` naming the input and the problem. Every model module validates through these."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["check_fields", "finite", "nonnegative", "positive", "scalar_or_array"]


def finite(name: str, value) -> np.ndarray:
    """``value`` as a float array, or ValueError unless every element is finite.

    Parameters
    ----------
    name : str
        The input's name, quoted in the error message.
    value : float or array_like
        The value to check (any unit; it is returned unchanged apart from the conversion).

    Returns
    -------
    ndarray
        ``value`` as a float array (0-d for a scalar).

    Raises
    ------
    ValueError
        Naming ``name`` when an element is NaN or infinite.

    Examples
    --------
    >>> finite("length", [1, 2.5]).tolist()
    [1.0, 2.5]
    >>> finite("length", float("nan"))
    Traceback (most recent call last):
    ...
    ValueError: length must be finite, got nan
    """
    if isinstance(value, (float, int)) and math.isfinite(value):  # one valid number: no array reductions
        return np.asarray(value, dtype=float)
    x = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(x)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return x


def nonnegative(name: str, value) -> np.ndarray:
    """``value`` as a float array, or ValueError unless every element is finite and >= 0.

    Parameters
    ----------
    name : str
        The input's name, quoted in the error message.
    value : float or array_like
        The value to check (any unit).

    Returns
    -------
    ndarray
        ``value`` as a float array (0-d for a scalar).

    Raises
    ------
    ValueError
        Naming ``name`` when an element is negative, NaN or infinite.

    Examples
    --------
    >>> float(nonnegative("gap", 0))
    0.0
    >>> nonnegative("gap", -1)
    Traceback (most recent call last):
    ...
    ValueError: gap must be non-negative, got -1
    """
    if isinstance(value, (float, int)) and math.isfinite(value) and value >= 0:  # one valid number
        return np.asarray(value, dtype=float)
    x = finite(name, value)
    if np.any(x < 0):
        raise ValueError(f"{name} must be non-negative, got {value!r}")
    return x


def positive(name: str, value) -> np.ndarray:
    """``value`` as a float array, or ValueError unless every element is finite and positive.

    Parameters
    ----------
    name : str
        The input's name, quoted in the error message.
    value : float or array_like
        The value to check (any unit).

    Returns
    -------
    ndarray
        ``value`` as a float array (0-d for a scalar).

    Raises
    ------
    ValueError
        Naming ``name`` when an element is zero, negative, NaN or infinite.

    Examples
    --------
    >>> positive("mass", [0.5, 2]).tolist()
    [0.5, 2.0]
    >>> positive("mass", 0)
    Traceback (most recent call last):
    ...
    ValueError: mass must be positive and finite, got 0
    """
    if isinstance(value, (float, int)) and math.isfinite(value) and value > 0:  # one valid number
        return np.asarray(value, dtype=float)
    x = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(x)) or np.any(x <= 0):
        raise ValueError(f"{name} must be positive and finite, got {value!r}")
    return x


def scalar_or_array(x: np.ndarray):
    """A Python float for a 0-d result, the array otherwise.

    Parameters
    ----------
    x : ndarray
        A result computed with array arithmetic (any unit).

    Returns
    -------
    float or ndarray
        ``x.item()`` when ``x`` is 0-d, ``x`` itself otherwise.

    Examples
    --------
    >>> import numpy as np
    >>> scalar_or_array(np.asarray(2.0)), scalar_or_array(np.array([1.0, 2.0])).shape
    (2.0, (2,))
    """
    return x.item() if np.ndim(x) == 0 else x


def check_fields(obj, *, positive_fields=(), nonnegative_fields=(), finite_fields=()) -> None:
    """Validate scalar fields of a frozen dataclass in place, storing them as ``float``.

    Call it from ``__post_init__``: a wrong input then fails at construction with its name.

    Parameters
    ----------
    obj : dataclass instance
        The parameter object (frozen dataclasses are updated with ``object.__setattr__``).
    positive_fields, nonnegative_fields, finite_fields : iterable of str
        Field names that must be > 0, >= 0, or merely finite.

    Raises
    ------
    ValueError
        Naming the class and the field, e.g. ``Valve.k_vp must be positive and finite, got -1.0``;
        also for a bool or a non-number.

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @dataclass(frozen=True)
    ... class Spring:
    ...     k: float
    ...     def __post_init__(self):
    ...         check_fields(self, positive_fields=("k",))
    >>> Spring(2).k
    2.0
    >>> Spring(-1.0)
    Traceback (most recent call last):
    ...
    ValueError: Spring.k must be positive and finite, got -1.0
    """
    cls = type(obj).__name__
    for names, check in ((positive_fields, positive), (nonnegative_fields, nonnegative), (finite_fields, finite)):
        for name in names:
            value = getattr(obj, name)
            if isinstance(value, bool):
                raise ValueError(f"{cls}.{name} must be a number, got {value!r}")
            try:
                number = float(value)
            except (TypeError, ValueError):
                raise ValueError(f"{cls}.{name} must be a number, got {value!r}") from None
            object.__setattr__(obj, name, float(check(f"{cls}.{name}", number)))
