"""Folders replaced as whole generations: advisory locks, crash recovery, copy-on-write copies, atomic swaps.

A writer, under :func:`lock` (exclusive; readers take it shared), calls :func:`recover` to clean up after a crashed
writer, builds the next generation in :func:`sibling` ``(path, "tmp")`` (:func:`copy_generation` hard-links the
immutable files and copies the folder written in place), fsyncs it (:func:`fsync_tree`) and makes it live with
:func:`swap`: one ``renameat2(RENAME_EXCHANGE)`` on Linux, elsewhere two renames that the next :func:`recover` rolls
back if a crash falls between them. Used by :mod:`hysteroguide.datasets.store` (the writer) and
:mod:`hysteroguide.datasets.demos` (the readers' shared lock).
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import shutil
import threading
import uuid
from collections.abc import Iterator
from pathlib import Path

try:  # POSIX advisory locks; elsewhere appends are not protected against concurrent writers
    import fcntl
except ImportError:  # pragma: no cover
    fcntl = None  # type: ignore[assignment]


def sibling(path: Path, kind: str) -> Path:
    return path.with_name(f".{path.name}.{kind}-{uuid.uuid4().hex[:12]}")


_HELD = threading.local()


@contextlib.contextmanager
def lock(path: Path, *, shared: bool = False) -> Iterator[None]:
    """Advisory lock on ``.NAME.lock`` beside the folder (shared for readers, exclusive for writers).

    Re-entrant within a thread (flock would otherwise deadlock against the same thread's own lock).
    """
    lock_file = path.with_name(f".{path.name}.lock")
    held: set[str] = _HELD.__dict__.setdefault("paths", set())
    key = str(lock_file.absolute())
    if key in held:
        yield
        return
    fh = None
    if fcntl is not None:
        try:
            if not shared:
                path.parent.mkdir(parents=True, exist_ok=True)
            fh = open(lock_file, "a")  # noqa: SIM115
        except OSError:
            if not shared:
                raise
            fh = None  # a read-only or missing folder: read without a lock
    try:
        if fh is not None:
            fcntl.flock(fh, fcntl.LOCK_SH if shared else fcntl.LOCK_EX)
        held.add(key)
        yield
    finally:
        held.discard(key)
        if fh is not None:
            fh.close()  # releases the lock


def recover(path: Path) -> None:
    """Clean up after a crashed writer (called under the exclusive lock)."""
    if not path.parent.is_dir():
        return
    leftovers = sorted(p for p in path.parent.iterdir()
                       if p.name.startswith((f".{path.name}.tmp-", f".{path.name}.old-")) and p.is_dir())
    if not path.exists():
        olds = [p for p in leftovers if p.name.startswith(f".{path.name}.old-")]
        if olds:  # a two-rename swap was cut between its renames: roll back to the last committed dataset
            os.rename(olds[0], path)
            leftovers.remove(olds[0])
    for p in leftovers:
        shutil.rmtree(p, ignore_errors=True)


def copy_generation(src: Path, dst: Path, copied: str) -> None:
    """Copy a generation folder: its subfolder ``copied`` (written in place by its writer) really, everything else
    by hard link (immutable files)."""

    def link_or_copy(a: str, b: str) -> None:
        try:
            os.link(a, b)
        except OSError:
            shutil.copy2(a, b)

    shutil.copytree(src, dst, copy_function=link_or_copy, ignore=lambda d, names: [copied] if d == str(src)
                    else [])
    shutil.copytree(src / copied, dst / copied, copy_function=shutil.copy2)


def swap(new: Path, live: Path) -> Path:
    """Make ``new`` the live folder; return the path now holding the previous generation (to delete)."""
    if exchange(new, live):
        fsync_dir(live.parent)
        return new
    old = sibling(live, "old")
    os.rename(live, old)
    os.rename(new, live)
    fsync_dir(live.parent)
    return old


def exchange(a: Path, b: Path) -> bool:
    """Atomically exchange two paths with Linux ``renameat2(RENAME_EXCHANGE)``; False where unsupported."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd, rename_exchange = -100, 2
    renameat2.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    renameat2.restype = ctypes.c_int
    return renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0


def fsync_tree(root: Path) -> None:
    for dirpath, _dirs, files in os.walk(root):
        for name in files:
            fd = os.open(os.path.join(dirpath, name), os.O_RDONLY)
            try:
                os.fsync(fd)
            finally:
                os.close(fd)
        fsync_dir(Path(dirpath))


def fsync_dir(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
