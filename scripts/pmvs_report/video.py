"""run.mp4: the camera view beside the external `overview` camera (frames/overview_*.png, written
by `pmvs run --video`), with the iteration and the feature-error norm drawn on, and, when the run
wrote depth frames (output.depth_frames), the metric depth as a colour map on one scale beside
them (the latest depth frame at or before each frame); H.264 by ffmpeg."""
import bisect
import os
import shutil
import subprocess

import matplotlib
import matplotlib.image as mpimg
import matplotlib.pyplot as plt
import numpy as np

from .figures import _depth_mm


def _rgb(path):
    img = mpimg.imread(path)
    if img.dtype != np.uint8:
        img = (np.clip(img, 0, 1) * 255 + 0.5).astype(np.uint8)
    if img.ndim == 2:
        img = np.repeat(img[..., None], 3, axis=2)
    return img[..., :3]


def _fit_height(img, h):
    """Nearest-neighbour resize to height h (the two cameras may differ in size)."""
    if img.shape[0] == h:
        return img
    w = max(2, int(round(img.shape[1] * h / img.shape[0])))
    r = (np.arange(h) * img.shape[0] / h).astype(int)
    c = (np.arange(w) * img.shape[1] / w).astype(int)
    return img[r][:, c]


class _TextRenderer:
    """White monospace text on a translucent black box, as a small RGBA array (rendering only
    the box per frame keeps the video fast)."""

    def __init__(self, fontsize):
        self.fig = plt.figure(figsize=(1, 1), dpi=100)
        self.fig.patch.set_alpha(0)
        self.txt = self.fig.text(0, 0, "", color="white", fontsize=fontsize, family="monospace",
                                 va="bottom", ha="left",
                                 bbox=dict(boxstyle="square,pad=0.3", fc="black", ec="none",
                                           alpha=0.6))

    def render(self, text):
        self.txt.set_text(text)
        r = self.fig.canvas.get_renderer()
        bb = self.txt.get_window_extent(r)  # the text alone; the box adds pad = 0.3 em
        pad = 0.3 * self.txt.get_fontsize() * self.fig.dpi / 72
        wpx, hpx = int(np.ceil(bb.width + 2 * pad)) + 2, int(np.ceil(bb.height + 2 * pad)) + 2
        self.fig.set_size_inches(wpx / 100, hpx / 100)
        self.txt.set_position(((pad + 1) / wpx, (pad + 1) / hpx))
        self.fig.canvas.draw()
        return np.asarray(self.fig.canvas.buffer_rgba()).copy()

    def close(self):
        plt.close(self.fig)


def _blend(canvas, rgba, x, y):
    h = min(rgba.shape[0], canvas.shape[0] - y)
    w = min(rgba.shape[1], canvas.shape[1] - x)
    if h <= 0 or w <= 0:
        return
    src = rgba[:h, :w].astype(np.float32)
    alpha = src[..., 3:4] / 255.0
    dst = canvas[y: y + h, x: x + w].astype(np.float32)
    canvas[y: y + h, x: x + w] = (dst * (1 - alpha) + src[..., :3] * alpha + 0.5).astype(np.uint8)


def depth_scale(paths):
    """(lo, hi) in mm: the 1st and 99th percentiles of the seen depth over up to 20 of the frames,
    or None when none sees anything."""
    step = max(1, len(paths) // 20)
    seen = [d[np.isfinite(d)] for d in (_depth_mm(p) for p in paths[::step])]
    seen = [s for s in seen if s.size]
    if not seen:
        return None
    lo, hi = np.percentile(np.concatenate(seen), [1, 99])
    return float(lo), float(max(hi, lo + 1))


def depth_rgb(path, lo, hi):
    """A depth frame as viridis colours, lo to hi mm; black where nothing is seen."""
    d = _depth_mm(path)
    rgb = matplotlib.colormaps["viridis"](np.clip((d - lo) / (hi - lo), 0, 1))[..., :3]
    rgb[~np.isfinite(d)] = 0
    return (rgb * 255 + 0.5).astype(np.uint8)


def write_video(run, out_path, fps=15, max_frames=300, ffmpeg=None):
    """Writes out_path; returns it, or None when there are no overview frames or no ffmpeg."""
    ffmpeg = ffmpeg or shutil.which("ffmpeg")
    cams = dict(run.frames("frame"))
    views = [(i, p) for i, p in run.frames("overview") if i in cams]
    if not views or not ffmpeg:
        return None
    if len(views) > max_frames:
        keep = np.unique(np.linspace(0, len(views) - 1, max_frames).round().astype(int))
        views = [views[k] for k in keep]
    err = {}
    if run.has("iteration", "error_norm"):
        err = dict(zip(run.log["iteration"].astype(int), run.log["error_norm"]))

    depths = run.frames("depth")
    scale = depth_scale([p for _, p in depths]) if depths else None
    depth_its = [i for i, _ in depths]

    a0 = _fit_height(_rgb(cams[views[0][0]]), _rgb(views[0][1]).shape[0])
    h = a0.shape[0] + a0.shape[0] % 2
    cam_w = a0.shape[1]
    view_w = _fit_height(_rgb(views[0][1]), h).shape[1]
    w = cam_w + view_w + (cam_w if scale else 0)
    w += w % 2
    fs = max(8, h // 32)
    label = _TextRenderer(fs)
    overlay = label.render("iteration 00000\n|e| = 0.000e+00")
    cam_label, view_label = label.render("camera"), label.render("overview")
    if scale:
        depth_label = label.render(f"depth {scale[0]:.0f}-{scale[1]:.0f} mm")

    cmd = [ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
           "-pix_fmt", "rgb24", "-s", f"{w}x{h}", "-r", str(fps), "-i", "-",
           "-c:v", "libx264", "-preset", "veryfast", "-crf", "23", "-pix_fmt", "yuv420p",
           "-movflags", "+faststart", out_path]
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE)
    canvas = np.zeros((h, w, 3), np.uint8)
    m = max(4, h // 80)  # margin, px
    try:
        for it, vpath in views:
            a = _fit_height(_rgb(cams[it]), h)
            b = _fit_height(_rgb(vpath), h)
            canvas[:] = 0
            canvas[: a.shape[0], : a.shape[1]] = a
            bw = min(b.shape[1], w - a.shape[1])
            canvas[: b.shape[0], a.shape[1]: a.shape[1] + bw] = b[:, :bw]
            e = err.get(it, float("nan"))
            overlay = label.render(f"iteration {it:5d}\n|e| = {e:.3e}")
            _blend(canvas, overlay, m, m)
            _blend(canvas, cam_label, m, h - cam_label.shape[0] - m)
            _blend(canvas, view_label, cam_w + m, h - view_label.shape[0] - m)
            k = bisect.bisect_right(depth_its, it) - 1
            if scale and k >= 0:
                dpanel = _fit_height(depth_rgb(depths[k][1], *scale), h)
                x0 = cam_w + view_w
                dw = min(dpanel.shape[1], w - x0)
                canvas[: dpanel.shape[0], x0: x0 + dw] = dpanel[:, :dw]
                _blend(canvas, depth_label, x0 + m, h - depth_label.shape[0] - m)
            proc.stdin.write(canvas.tobytes())
    finally:
        proc.stdin.close()
        rc = proc.wait()
        label.close()
    if rc != 0:
        raise RuntimeError(f"ffmpeg failed ({rc}): {' '.join(cmd)}")
    return out_path
