"""A content-addressed cache of executed notebooks.

An entry holds what one run of a notebook produced (the executed notebook,
its claims report and the files it wrote under ``_build/artifacts/<paper>/``)
under a key that is the SHA-256 of everything the run depends on:

* the notebook's source (the ``.ipynb`` file's bytes);
* the parameters papermill injects (names and values, ``repr`` of each);
* every file of ``data/<paper>/``;
* the library's source (every file of the imported ``mechrepro`` package, i.e. ``lib/mechrepro/``);
* ``environment.txt`` (the pinned runtime);
* the Python version (``sys.version`` and the implementation).

An entry is reused only when its key matches exactly (correct before
clever: editing any file of the library reruns every notebook). Each entry
lists the SHA-256 of its files; an entry whose files are missing or do not
match (an interrupted write, a disk error, a hand edit) is treated as
absent and removed, so the notebook reruns rather than the runner failing.

Layout: ``<cache>/<paper>/<key>/`` with ``entry.json``, ``executed.ipynb``,
``claims.json`` and ``artifacts/``. Entries are written to a temporary
folder and renamed into place, so a reader never sees half an entry; only
the newest :data:`KEEP` entries of each paper are kept.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import shutil
import sys
import time
import uuid
from dataclasses import dataclass
from pathlib import Path

__all__ = ["KEEP", "CacheEntry", "KeyParts", "NotebookCache", "hash_dir", "hash_file", "key_parts", "library_dir"]

FORMAT = 1  # bump when the layout or the key's definition changes
KEEP = 8  # entries kept per paper (other parameter sets, earlier versions)
_SKIP_DIRS = {"__pycache__", ".ipynb_checkpoints", ".pytest_cache", ".mypy_cache", ".ruff_cache"}
_SKIP_SUFFIXES = (".pyc", ".pyo", ".egg-info")


def hash_file(path: Path) -> str:
    """SHA-256 of a file's bytes (hex); ``"missing"`` if it does not exist.

    Parameters
    ----------
    path : path
        The file.

    Returns
    -------
    str
        The hexadecimal digest, or ``"missing"``.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (folder / "a.txt").write_bytes(b"abc")
    >>> hash_file(folder / "a.txt")[:16], hash_file(folder / "absent.txt")
    ('ba7816bf8f01cfea', 'missing')
    """
    path = Path(path)
    if not path.is_file():
        return "missing"
    h = hashlib.sha256()
    with path.open("rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def hash_dir(path: Path) -> str:
    """SHA-256 over the relative paths and contents of every file below ``path``.

    Caches and byte-compiled files (``__pycache__``, ``*.pyc``, ``*.egg-info``)
    are left out; ``"missing"`` if the folder does not exist.

    Parameters
    ----------
    path : path
        The folder.

    Returns
    -------
    str
        The hexadecimal digest, or ``"missing"``.

    Examples
    --------
    A byte-compiled file does not change the digest; a renamed file does:

    >>> import pathlib, tempfile
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (folder / "a.py").write_text("x = 1")
    >>> before = hash_dir(folder)
    >>> _ = (folder / "a.pyc").write_bytes(b"compiled")
    >>> hash_dir(folder) == before
    True
    >>> _ = (folder / "a.py").rename(folder / "b.py")
    >>> hash_dir(folder) == before
    False
    """
    path = Path(path)
    if not path.is_dir():
        return "missing"
    h = hashlib.sha256()
    for dirpath, dirnames, filenames in os.walk(path):
        dirnames[:] = sorted(d for d in dirnames if d not in _SKIP_DIRS and not d.endswith(_SKIP_SUFFIXES))
        for name in sorted(filenames):
            if name.endswith(_SKIP_SUFFIXES):
                continue
            full = Path(dirpath) / name
            h.update(full.relative_to(path).as_posix().encode() + b"\0" + hash_file(full).encode() + b"\n")
    return h.hexdigest()


def library_dir() -> Path:
    """The folder of the ``mechrepro`` package that notebooks import (``lib/mechrepro``).

    Returns
    -------
    pathlib.Path
        The package's folder (resolved).
    """
    import mechrepro

    return Path(mechrepro.__file__).resolve().parent


@dataclass(frozen=True)
class KeyParts:
    """The digests a cache key is made of (see the module docstring).

    Parameters
    ----------
    notebook : str
        Digest of the notebook file.
    parameters : str
        Digest of the injected parameters.
    data : str
        Digest of the paper's ``data/<paper>/`` folder.
    library : str
        Digest of the library's source folder.
    environment : str
        Digest of ``environment.txt``.
    python : str
        The Python implementation and version (in clear).
    """

    notebook: str
    parameters: str
    data: str
    library: str
    environment: str
    python: str

    @property
    def key(self) -> str:
        """The entry's key: SHA-256 of the parts."""
        text = json.dumps({"format": FORMAT, **self.as_dict()}, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()

    def as_dict(self) -> dict[str, str]:
        """The parts by name, as stored in an entry's ``entry.json``.

        Returns
        -------
        dict of str to str
            Part name -> digest, in field order.
        """
        return {name: getattr(self, name) for name in self.__dataclass_fields__}

    def changed(self, other: dict) -> list[str]:
        """The names of the parts that differ from ``other`` (an earlier entry's parts).

        Parameters
        ----------
        other : dict
            An earlier entry's parts (:meth:`as_dict`); a missing part counts as changed.

        Returns
        -------
        list of str
            The changed parts, in field order.

        Examples
        --------
        >>> now = KeyParts("n1", "p", "d", "l2", "e", "py")
        >>> now.changed({"notebook": "n0", "parameters": "p", "data": "d", "library": "l1", "environment": "e"})
        ['notebook', 'library', 'python']
        """
        return [name for name, value in self.as_dict().items() if other.get(name) != value]


def key_parts(root: Path, paper: str, parameters: dict, *, library: Path | None = None,
              library_digest: str | None = None) -> KeyParts:
    """The cache key parts of running ``notebooks/<paper>.ipynb`` of the book at ``root``.

    Parameters
    ----------
    root : path
        The book's root.
    paper : str
        The paper's slug.
    parameters : dict
        Every parameter papermill injects (the runner's and the user's).
    library : path, optional
        The library's source folder (default: :func:`library_dir`).
    library_digest : str, optional
        Its :func:`hash_dir`, when already computed (several papers in one run).

    Returns
    -------
    KeyParts
        The digests of the notebook, the parameters, the paper's data, the library and the environment, and
        the Python version.
    """
    root = Path(root)
    params = repr(sorted(parameters.items()))
    return KeyParts(
        notebook=hash_file(root / "notebooks" / f"{paper}.ipynb"),
        parameters=hashlib.sha256(params.encode()).hexdigest(),
        data=hash_dir(root / "data" / paper),
        library=library_digest or hash_dir(library or library_dir()),
        environment=hash_file(root / "environment.txt"),
        python=f"{platform.python_implementation()} {sys.version}",
    )


@dataclass(frozen=True)
class CacheEntry:
    """A valid cache entry.

    Parameters
    ----------
    path : pathlib.Path
        The entry's folder (``<cache>/<paper>/<key>``).
    meta : dict
        Its ``entry.json``: key, paper, parts, run time (``seconds``), creation time and file digests.
    """

    path: Path
    meta: dict

    @property
    def seconds(self) -> float:
        """Wall time of the run that produced it, s."""
        return float(self.meta.get("seconds", float("nan")))

    @property
    def executed(self) -> Path:
        """The executed notebook of the entry."""
        return self.path / "executed.ipynb"

    @property
    def claims(self) -> Path:
        """The claims JSON report of the entry (it may be absent)."""
        return self.path / "claims.json"

    @property
    def artifacts(self) -> Path:
        """The folder of the run's other outputs (it may be absent)."""
        return self.path / "artifacts"


class NotebookCache:
    """The cache folder of a build (by default ``<build>/cache``).

    Parameters
    ----------
    path : path
        The cache folder; created when the first entry is stored.
    """

    def __init__(self, path: str | Path):
        self.path = Path(path)

    def _dir(self, paper: str, key: str) -> Path:
        return self.path / paper / key

    def lookup(self, paper: str, parts: KeyParts) -> tuple[CacheEntry | None, str]:
        """The valid entry for ``parts``, or ``None`` and the reason there is none.

        The reason names what changed since the newest entry of the paper
        (``"library changed"``), ``"not cached yet"``, or the corruption
        found (the corrupted entry is removed).

        Parameters
        ----------
        paper : str
            The paper's slug.
        parts : KeyParts
            The key parts of the run wanted (:func:`key_parts`).

        Returns
        -------
        tuple
            ``(entry, reason)``: the :class:`CacheEntry` and ``""`` on a hit; ``None`` and the reason otherwise.
        """
        entry_dir = self._dir(paper, parts.key)
        if entry_dir.is_dir():
            problem = self._verify(entry_dir)
            if problem is None:
                return CacheEntry(entry_dir, json.loads((entry_dir / "entry.json").read_text(encoding="utf-8"))), ""
            shutil.rmtree(entry_dir, ignore_errors=True)
            return None, f"cache entry unusable ({problem}): removed"
        newest = self._newest(paper)
        if newest is None:
            return None, "not cached yet"
        changed = parts.changed(newest.get("parts", {}))
        return None, (" and ".join(changed) + " changed") if changed else "not cached yet"

    def _verify(self, entry_dir: Path) -> str | None:
        """None if the entry is complete and intact, else what is wrong."""
        try:
            meta = json.loads((entry_dir / "entry.json").read_text(encoding="utf-8"))
            files = meta["files"]
        except (OSError, ValueError, KeyError, TypeError) as exc:
            return f"entry.json unreadable: {type(exc).__name__}"
        if not isinstance(files, dict) or "executed.ipynb" not in files or meta.get("key") != entry_dir.name:
            return "entry.json incomplete"
        for rel, digest in files.items():
            if hash_file(entry_dir / rel) != digest:
                return f"{rel} missing or altered"
        return None

    def _entries(self, paper: str) -> list[tuple[float, Path, dict]]:
        out = []
        folder = self.path / paper
        if not folder.is_dir():
            return out
        for d in folder.iterdir():
            if d.name.startswith("."):
                continue
            try:
                meta = json.loads((d / "entry.json").read_text(encoding="utf-8"))
                out.append((float(meta.get("created", 0.0)), d, meta))
            except (OSError, ValueError, TypeError):
                continue
        return sorted(out, key=lambda t: t[0], reverse=True)

    def _newest(self, paper: str) -> dict | None:
        entries = self._entries(paper)
        return entries[0][2] if entries else None

    def store(self, paper: str, parts: KeyParts, executed: Path, *, claims: Path | None, artifacts: Path | None,
              seconds: float) -> CacheEntry | None:
        """Store one run's outputs; returns the entry, or ``None`` if it could not be written.

        A failure to write (a full disk, a read-only folder) costs only the
        cache, never the run. Only the newest :data:`KEEP` entries of the paper are kept.

        Parameters
        ----------
        paper : str
            The paper's slug.
        parts : KeyParts
            The run's key parts.
        executed : pathlib.Path
            The executed notebook.
        claims : pathlib.Path or None
            The run's claims JSON report (stored if it exists).
        artifacts : pathlib.Path or None
            A folder of further outputs (stored if it exists).
        seconds : float
            Wall time of the run, s.

        Returns
        -------
        CacheEntry or None
            The stored entry, or ``None`` when it could not be written.

        Examples
        --------
        >>> import pathlib, tempfile
        >>> build = pathlib.Path(tempfile.mkdtemp())
        >>> _ = (build / "run.ipynb").write_text("{}")
        >>> cache, parts = NotebookCache(build / "cache"), KeyParts("n", "p", "d", "l", "e", "py")
        >>> entry = cache.store("demo", parts, build / "run.ipynb", claims=None, artifacts=None, seconds=1.5)
        >>> hit, why = cache.lookup("demo", parts)
        >>> hit.seconds, why
        (1.5, '')
        >>> cache.lookup("demo", KeyParts("n", "p", "d", "l2", "e", "py"))
        (None, 'library changed')
        """
        key = parts.key
        tmp = self.path / paper / f".tmp-{uuid.uuid4().hex}"
        try:
            tmp.mkdir(parents=True)
            shutil.copy2(executed, tmp / "executed.ipynb")
            if claims is not None and claims.is_file():
                shutil.copy2(claims, tmp / "claims.json")
            if artifacts is not None and artifacts.is_dir():
                shutil.copytree(artifacts, tmp / "artifacts")
            files = {p.relative_to(tmp).as_posix(): hash_file(p) for p in sorted(tmp.rglob("*")) if p.is_file()}
            meta = {"format": FORMAT, "key": key, "paper": paper, "parts": parts.as_dict(), "seconds": seconds,
                    "created": time.time(), "files": files}
            (tmp / "entry.json").write_text(json.dumps(meta, indent=1) + "\n", encoding="utf-8")
            final = self._dir(paper, key)
            if final.exists():
                shutil.rmtree(final, ignore_errors=True)
            os.replace(tmp, final)
        except OSError:
            shutil.rmtree(tmp, ignore_errors=True)
            return None
        for _, old, _ in self._entries(paper)[KEEP:]:
            shutil.rmtree(old, ignore_errors=True)
        return CacheEntry(final, meta)
