"""The headless endoscope camera: the deformed visual surface seen from the scope tip (moderngl on EGL).

``EndoscopeCamera(anatomy, CameraSpec(...)).render(pose, nodes=...)`` gives a :class:`Frame` (RGB uint8 with a
top-left origin, metric depth, face ids). moderngl is imported only when a camera is made: without it (or
without EGL) :class:`RenderUnavailable` names the ``render`` extra and the Debian packages, and the rest of the
package works as before. The camera module (numba kernels) is imported on first use too.
"""

from .context import DEBIAN_PACKAGES, RenderUnavailable, close_context, gl_context
from .optics import CameraSpec, ViewFrame, projection_matrix, view_frame


def __getattr__(name: str):
    if name in ("EndoscopeCamera", "Frame"):  # lazy: the camera brings the numba kernels
        from . import camera

        return getattr(camera, name)
    raise AttributeError(name)


__all__ = ["DEBIAN_PACKAGES", "CameraSpec", "EndoscopeCamera", "Frame", "RenderUnavailable", "ViewFrame",
           "close_context", "gl_context", "projection_matrix", "view_frame"]
