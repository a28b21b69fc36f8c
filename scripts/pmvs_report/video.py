"""run.mp4: the camera view beside the external `overview` camera (frames/overview_*.png, written
by `pmvs run --video`), with the iteration and the feature-error norm drawn on; H.264 by ffmpeg."""
import os
import shutil
import subprocess

import matplotlib.image as mpimg
import matplotlib.pyplot as plt
import numpy as np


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

    first = _rgb(views[0][1])
    h = first.shape[0] + first.shape[0] % 2
    w = _fit_height(_rgb(cams[views[0][0]]), h).shape[1] + _fit_height(first, h).shape[1]
    w += w % 2
    dpi = 100
    fig = plt.figure(figsize=(w / dpi, h / dpi), dpi=dpi)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_axis_off()
    canvas = np.zeros((h, w, 3), np.uint8)
    im = ax.imshow(canvas, interpolation="nearest", aspect="auto")
    box = dict(boxstyle="round,pad=0.3", fc="black", ec="none", alpha=0.6)
    fs = max(8, h // 32)
    txt = ax.text(0.01, 0.98, "", transform=ax.transAxes, va="top", ha="left", color="white",
                  fontsize=fs, family="monospace", bbox=box)
    cam_w = _fit_height(_rgb(cams[views[0][0]]), h).shape[1]
    ax.text(0.01, 0.02, "camera", transform=ax.transAxes, color="white", fontsize=fs, bbox=box)
    ax.text(cam_w / w + 0.01, 0.02, "overview", transform=ax.transAxes, color="white",
            fontsize=fs, bbox=box)

    cmd = [ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
           "-pix_fmt", "rgba", "-s", f"{w}x{h}", "-r", str(fps), "-i", "-",
           "-c:v", "libx264", "-preset", "veryfast", "-crf", "23", "-pix_fmt", "yuv420p",
           "-movflags", "+faststart", out_path]
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE)
    try:
        for it, vpath in views:
            a = _fit_height(_rgb(cams[it]), h)
            b = _fit_height(_rgb(vpath), h)
            canvas[:] = 0
            canvas[: a.shape[0], : a.shape[1]] = a
            bw = min(b.shape[1], w - a.shape[1])
            canvas[: b.shape[0], a.shape[1]: a.shape[1] + bw] = b[:, :bw]
            im.set_data(canvas)
            e = err.get(it, float("nan"))
            txt.set_text(f"iteration {it:5d}\n|e| = {e:.3e}")
            fig.canvas.draw()
            buf = np.asarray(fig.canvas.buffer_rgba())
            proc.stdin.write(buf[:h, :w].tobytes())
    finally:
        proc.stdin.close()
        rc = proc.wait()
        plt.close(fig)
    if rc != 0:
        raise RuntimeError(f"ffmpeg failed ({rc}): {' '.join(cmd)}")
    return out_path
