"""The one GL context of the process: moderngl on a standalone EGL context (Mesa llvmpipe on the CPU).

:func:`gl_context` creates it the first time (EGL, OpenGL 3.3 core, the GL renderer logged) and returns the same
context afterwards; it belongs to the thread that created it (a use from another thread is refused). ``gc_mode``
is ``None``: every GL object is released explicitly (``EndoscopeCamera.close``), never by the garbage collector
on some other thread. ("context_gc" would queue even objects already released, and ``ctx.gc()`` then fails on
them: moderngl 5.13, issue #695.) :func:`close_context` releases the context (at exit too, from its thread).

moderngl is imported only here and only when a context is asked for, so the package and the paper env work
without it. Where it or EGL is missing, :class:`RenderUnavailable` says what to install, in one line.
"""

from __future__ import annotations

import atexit
import logging
import os
import threading
from typing import Any

log = logging.getLogger(__name__)

DEBIAN_PACKAGES = "libegl1 libegl-mesa0 libgl1-mesa-dri"  # EGL + Mesa's software rasteriser (stack-notes.md)
GL_REQUIRE = 330  # OpenGL 3.3 core: GLSL 330, gl_PrimitiveID in the fragment shader, float colour attachments
GC_MODE = None  # explicit release only (see above)
# llvmpipe rasterises in the calling thread: one thread per process, parallelism by processes, as the package
# sets for BLAS (hysteroguide/__init__.py). Read when the context is made; export it to choose otherwise.
LP_THREADS_DEFAULT = "0"

_lock = threading.Lock()
_ctx: Any = None
_owner: int | None = None
_default_fbo: Any = None


class RenderUnavailable(RuntimeError):
    """The endoscope camera cannot run here: moderngl or EGL is missing (the message says what to install)."""


def _hint(reason: str) -> str:
    first = (reason.strip().splitlines() or ["unknown error"])[0]
    return (f"the endoscope camera needs moderngl on an EGL context ({first}): pip install 'hysteroguide[render]' "
            f"and, on Debian/Ubuntu, apt-get install {DEBIAN_PACKAGES}")


def import_moderngl():
    """The moderngl module, or :class:`RenderUnavailable` naming the extra and the Debian packages."""
    try:
        import moderngl
    except ImportError as exc:
        raise RenderUnavailable(_hint(f"moderngl is not installed: {exc}")) from None
    return moderngl


def gl_context():
    """The process's moderngl context (created on first use, in the calling thread)."""
    global _ctx, _owner, _default_fbo
    with _lock:
        if _ctx is None:
            moderngl = import_moderngl()
            os.environ.setdefault("LP_NUM_THREADS", LP_THREADS_DEFAULT)
            try:
                ctx = moderngl.create_standalone_context(backend="egl", require=GL_REQUIRE)
            except Exception as exc:  # moderngl raises plain Exception for EGL failures
                raise RenderUnavailable(_hint(f"no EGL context: {exc}")) from None
            ctx.gc_mode = GC_MODE
            log.info("endoscope camera: GL renderer %s, %s", ctx.info.get("GL_RENDERER"), ctx.info.get("GL_VERSION"))
            _ctx, _owner, _default_fbo = ctx, threading.get_ident(), ctx.detect_framebuffer(0)
        check_thread()
        return _ctx


def check_thread() -> None:
    """Refuse use of the context from another thread than its creator's (EGL makes it current there only)."""
    if _owner is not None and threading.get_ident() != _owner:
        raise RuntimeError("the endoscope camera's GL context belongs to the thread that created it; render from "
                           "that thread (or one process per renderer)")


def bind_default_framebuffer() -> None:
    """Bind framebuffer 0 before a framebuffer is released: moderngl re-binds the previously bound framebuffer
    after creating one, which fails (GL_INVALID_OPERATION) if that one was deleted meanwhile."""
    if _default_fbo is not None:
        _default_fbo.use()


def renderer() -> str | None:
    """The GL renderer string of the context, ``None`` when none was created."""
    return None if _ctx is None else str(_ctx.info.get("GL_RENDERER"))


def close_context() -> None:
    """Release the process's context (cameras made on it must be closed first); a later call makes a new one."""
    global _ctx, _owner, _default_fbo
    with _lock:
        if _ctx is not None:
            _ctx.release()
            _ctx, _owner, _default_fbo = None, None, None


def _close_at_exit() -> None:
    if _ctx is not None and threading.get_ident() == _owner:  # EGL: only from the context's own thread
        close_context()


atexit.register(_close_at_exit)
