"""The endoscope view beside the force trace, frame by frame, as a GIF (Pillow) or an MP4 (ffmpeg, if present).

``write_endoscope_video(path, frames, times_s, trajectory)``: each frame of the video is the endoscope image
(upscaled to ``height_px``) and, to its right, |F| over the whole attempt (the trajectory's physics-rate force)
with a cursor at the frame's time and the part still to come greyed. The force plot is drawn once; frames only
move the cursor. Files are written atomically (a temporary file renamed into place).
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .._io import write_with  # noqa: E402
from ..trajectory import Trajectory  # noqa: E402

VIDEO_SUFFIXES = (".gif", ".mp4")
GIF_FPS = 15.0  # browsers clamp GIF frame delays below 20 ms; every second 30 Hz control step is kept
MP4_FPS = 30.0  # the env's control rate


def video_path_problem(path: Path) -> str | None:
    """Why ``path`` cannot take a video (one line), or ``None``: the suffix, a folder in the way, ffmpeg."""
    suffix = path.suffix.lower()
    if suffix not in VIDEO_SUFFIXES:
        return f"--video {path}: the file must end in .gif or .mp4"
    if path.is_dir():
        return f"--video {path}: is a folder"
    parent = path.parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        return f"--video {path}: {parent} is not a folder"
    if suffix == ".mp4" and shutil.which("ffmpeg") is None:
        return f"--video {path}: writing .mp4 needs ffmpeg on the PATH (not found); use a .gif"
    return None


def _force_panel(trajectory: Trajectory, height_px: int, width_px: int, limit_n: float | None):
    """(RGB image of |F| over time, function time -> pixel column)."""
    fig = plt.figure(figsize=(width_px / 100, height_px / 100), dpi=100)
    ax = fig.add_axes((0.14, 0.17, 0.82, 0.75))
    t, f = trajectory.time_s, trajectory.force_magnitude_n
    ax.plot(t, f, color="#7a1f2b", lw=1.2)
    if limit_n is not None:
        ax.axhline(limit_n, color="0.4", ls="--", lw=0.8)
    ax.set_xlim(0.0, max(float(t[-1]) if len(t) else 1.0, 1e-3))
    ax.set_ylim(0.0, max(float(f.max()) * 1.1 if len(f) else 1.0, 0.5))
    ax.set_xlabel("time (s)", fontsize=8)
    ax.set_ylabel("|force| on the scope (N)", fontsize=8)
    ax.tick_params(labelsize=7)
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())[:, :, :3].copy()
    x0, x1 = ax.get_xlim()
    (px0, _), (px1, _) = ax.transData.transform([(x0, 0.0), (x1, 0.0)])
    y_top = int(round(img.shape[0] - ax.get_window_extent().y1))
    y_bot = int(round(img.shape[0] - ax.get_window_extent().y0))
    plt.close(fig)

    def column(time_s: float) -> int:
        return int(round(px0 + (px1 - px0) * (time_s - x0) / (x1 - x0)))

    return img, column, (y_top, y_bot), int(round(px1))


def compose_frames(frames: list[np.ndarray], times_s: list[float], trajectory: Trajectory, *,
                   height_px: int = 256) -> list[np.ndarray]:
    """The video's frames: (height_px, 2.5·height_px, 3) uint8, the endoscope image left of the force trace."""
    from PIL import Image

    limit = (trajectory.metadata.get("env_config") or {}).get("unsafe_force_n")
    panel, column, (y0, y1), x_end = _force_panel(trajectory, height_px, int(1.5 * height_px), limit)
    out = []
    for rgb, t in zip(frames, times_s, strict=True):
        view = np.asarray(Image.fromarray(rgb).resize((height_px, height_px), Image.BILINEAR))
        p = panel.copy()
        x = min(max(column(t), 0), p.shape[1] - 1)
        future = p[y0:y1, x + 1:x_end]
        future[:] = (0.35 * future + 0.65 * 255).astype(np.uint8)
        p[y0:y1, max(x - 1, 0):x + 1] = (40, 40, 40)
        out.append(np.concatenate([view, p], axis=1))
    return out


def write_endoscope_video(path: str | Path, frames: list[np.ndarray], times_s: list[float],
                          trajectory: Trajectory, *, height_px: int = 256) -> Path:
    """Write the video of ``frames`` (RGB, at simulated ``times_s``) beside ``trajectory``'s force: a GIF at
    15 frames/s (every second frame) or an MP4 at 30 frames/s (ffmpeg)."""
    path = Path(path)
    problem = video_path_problem(path)
    if problem is not None:
        raise ValueError(problem)
    if not frames:
        raise ValueError("no frames to write")
    if path.suffix.lower() == ".gif":
        step = max(int(round(MP4_FPS / GIF_FPS)), 1)
        composed = compose_frames(frames[::step], times_s[::step], trajectory, height_px=height_px)
        return write_with(path, lambda p: _gif(p, composed, 1000.0 / GIF_FPS))
    composed = compose_frames(frames, times_s, trajectory, height_px=height_px)
    return write_with(path, lambda p: _mp4(p, composed, MP4_FPS))


def _gif(path: Path, frames: list[np.ndarray], duration_ms: float) -> None:
    from PIL import Image

    images = [Image.fromarray(f) for f in frames]
    images[0].save(path, format="GIF", save_all=True, append_images=images[1:], duration=int(round(duration_ms)),
                   loop=0, optimize=False)


def _mp4(path: Path, frames: list[np.ndarray], fps: float) -> None:
    h, w = frames[0].shape[:2]
    cmd = ["ffmpeg", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{w}x{h}",
           "-r", f"{fps:g}", "-i", "-", "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
           "-f", "mp4", str(path)]
    proc = subprocess.run(cmd, input=b"".join(np.ascontiguousarray(f).tobytes() for f in frames),
                          capture_output=True, check=False)
    if proc.returncode != 0:
        raise RuntimeError(f"ffmpeg failed: {proc.stderr.decode(errors='replace').strip().splitlines()[-1:]}")
