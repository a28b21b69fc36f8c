"""The paper's Fig. 2 panels (Bakthavatchalam et al., ICRA 2013) for one pmvs run.

Every plot_* function draws into an axes it is given, so campaign reports can lay panels out
their own way or overlay several runs (pass label=... / color=...)."""
import os

import matplotlib.image as mpimg
import matplotlib.pyplot as plt
import numpy as np
from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the 3d projection)

# Readable at paper size: a single-column panel is ~3.4 in wide.
STYLE = {
    "font.size": 8,
    "axes.titlesize": 9,
    "axes.labelsize": 8,
    "legend.fontsize": 7,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "lines.linewidth": 1.2,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "savefig.dpi": 200,
    "pdf.fonttype": 42,
}
PANEL_SIZE = (3.4, 2.6)  # inches
COLORS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]

# Mathtext labels of the moment features: one per entry of the C++ feature registry,
# src/features/feature_list.inc (tests/python/test_figures.py checks that the two agree).
FEATURE_LABELS = {
    "xg": r"$x_g$", "yg": r"$y_g$", "a": r"$a$", "xn": r"$x_n$", "yn": r"$y_n$",
    "an": r"$a_n$", "sx": r"$s_x$", "sy": r"$s_y$", "px": r"$p_x$", "py": r"$p_y$",
    "alpha": r"$\alpha$",
}

PANEL_TITLES = {
    "a": "(a) initial image", "b": "(b) desired image", "c": r"(c) feature errors $s - s^*$",
    "d": "(d) camera velocity", "e": "(e) camera pose error", "f": "(f) camera trajectory",
}
PANEL_FILES = {
    "a": "fig2a_initial", "b": "fig2b_desired", "c": "fig2c_feature_errors",
    "d": "fig2d_velocity", "e": "fig2e_pose", "f": "fig2f_trajectory",
}


def feature_label(name):
    """The mathtext label of a registered feature; any other name is shown as is."""
    return FEATURE_LABELS.get(name, name)


def _iters(run):
    return run.log["iteration"]


def plot_image(ax, path, title=None):
    """A camera image (gray PNG) with pixel axes."""
    if path and os.path.exists(path):
        img = mpimg.imread(path)
        if img.ndim == 3:
            img = img[..., :3].mean(axis=2)
        ax.imshow(img, cmap="gray", vmin=0, vmax=1, interpolation="antialiased")
        ax.set_xlabel("u (px)")
        ax.set_ylabel("v (px)")
    else:
        ax.text(0.5, 0.5, "no image\n(run with frames)", ha="center", va="center",
                transform=ax.transAxes)
        ax.set_xticks([])
        ax.set_yticks([])
    ax.grid(False)
    if title:
        ax.set_title(title)


def plot_feature_errors(ax, run, title=PANEL_TITLES["c"], legend=True):
    it = _iters(run)
    for k, name in enumerate(run.feature_names):
        col = "e_" + name
        if col in run.log:
            ax.plot(it, run.log[col], color=COLORS[k % len(COLORS)], label=feature_label(name))
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("iteration")
    unit = "dimensionless"
    if "alpha" in run.feature_names:
        unit += r"; $\alpha$: rad"
    ax.set_ylabel(r"$s - s^*$" + f" ({unit})")
    if title:
        ax.set_title(title)
    if legend:
        ax.legend(ncol=3, loc="best", handlelength=1.5, columnspacing=1.0)


def _twin_plot(ax, run, left, right, left_label, right_label, title):
    """Linear quantities (solid) on the left axis, angular ones (dashed) on a twin right axis."""
    it = _iters(run)
    ax2 = ax.twinx()
    ax2.grid(False)
    lines = []
    for k, (col, lab) in enumerate(left):
        if col in run.log:
            lines += ax.plot(it, run.log[col], color=COLORS[k], label=lab)
    for k, (col, lab) in enumerate(right):
        if col in run.log:
            lines += ax2.plot(it, run.log[col], color=COLORS[k + 3], ls="--", label=lab)
    ax.axhline(0, color="k", lw=0.5)
    ax2.axhline(0, color="0.4", lw=0.5, ls=":")
    ax.set_xlabel("iteration")
    ax.set_ylabel(left_label)
    ax2.set_ylabel(right_label)
    if title:
        ax.set_title(title)
    ax.legend(lines, [l.get_label() for l in lines], ncol=2, loc="best", handlelength=1.8,
              columnspacing=1.0)
    return ax2


def plot_velocity(ax, run, title=PANEL_TITLES["d"]):
    return _twin_plot(
        ax, run,
        [("v_vx", r"$v_x$"), ("v_vy", r"$v_y$"), ("v_vz", r"$v_z$")],
        [("v_wx", r"$\omega_x$"), ("v_wy", r"$\omega_y$"), ("v_wz", r"$\omega_z$")],
        r"linear $v$ (m/s), solid", r"angular $\omega$ (rad/s), dashed", title)


def plot_pose(ax, run, title=PANEL_TITLES["e"]):
    return _twin_plot(
        ax, run,
        [("pose_tx_mm", r"$t_x$"), ("pose_ty_mm", r"$t_y$"), ("pose_tz_mm", r"$t_z$")],
        [("pose_rx_deg", r"$\theta u_x$"), ("pose_ry_deg", r"$\theta u_y$"),
         ("pose_rz_deg", r"$\theta u_z$")],
        "translation (mm), solid", r"rotation $\theta u$ (deg), dashed", title)


def thetau_to_matrix(thetau_deg):
    w = np.radians(np.asarray(thetau_deg, dtype=float))
    th = np.linalg.norm(w)
    if th < 1e-12:
        return np.eye(3)
    k = w / th
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(th) * K + (1 - np.cos(th)) * K @ K


def _triad(ax, origin, R, length, label):
    for j, c in enumerate(("tab:red", "tab:green", "tab:blue")):
        d = R[:, j] * length
        ax.plot([origin[0], origin[0] + d[0]], [origin[1], origin[1] + d[1]],
                [origin[2], origin[2] + d[2]], color=c, lw=1.6)
    ax.text(origin[0], origin[1], origin[2], "  " + label, fontsize=7)


def plot_trajectory(ax, run, title=PANEL_TITLES["f"], color="k", label="camera path",
                    frames=True):
    """3D path of the optical centre in the desired camera frame (mm); triads of the initial and
    desired camera frames (x red, y green, z blue = optical axis)."""
    p = np.stack([run.log["pose_tx_mm"], run.log["pose_ty_mm"], run.log["pose_tz_mm"]], axis=1)
    ax.plot(p[:, 0], p[:, 1], p[:, 2], color=color, lw=1.2, label=label)
    ax.scatter(*p[0], color="tab:orange", s=12, depthshade=False, label="initial")
    ax.scatter(0, 0, 0, color="tab:green", s=12, depthshade=False, label="desired")
    pts = np.vstack([p, np.zeros((1, 3))])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    span = max(float((hi - lo).max()), 1.0)
    if frames:
        r0 = [run.log[c][0] for c in ("pose_rx_deg", "pose_ry_deg", "pose_rz_deg")]
        _triad(ax, p[0], thetau_to_matrix(r0), 0.2 * span, "initial")
        _triad(ax, np.zeros(3), np.eye(3), 0.2 * span, "desired")
    c = (lo + hi) / 2
    half = 0.6 * span
    ax.set_xlim(c[0] - half, c[0] + half)
    ax.set_ylim(c[1] - half, c[1] + half)
    ax.set_zlim(c[2] - half, c[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x (mm)", labelpad=-4)
    ax.set_ylabel("y (mm)", labelpad=-4)
    ax.set_zlabel("z (mm)", labelpad=-4)
    ax.tick_params(pad=-2)
    ax.view_init(elev=22, azim=-58)
    if title:
        ax.set_title(title)
    handles, labels = ax.get_legend_handles_labels()
    if frames:
        for c, lab in (("tab:red", "x axis"), ("tab:green", "y axis"), ("tab:blue", "z (optical) axis")):
            handles.append(plt.Line2D([], [], color=c, lw=1.6))
            labels.append(lab)
    ax.legend(handles, labels, loc="upper left", fontsize=6, handlelength=1.2, ncol=2,
              bbox_to_anchor=(-0.05, 1.02))


def _save(fig, out_dir, stem, pdf=True, tight=True):
    bbox = "tight" if tight else None
    paths = [os.path.join(out_dir, stem + ".png")]
    fig.savefig(paths[0], bbox_inches=bbox)
    if pdf:
        paths.append(os.path.join(out_dir, stem + ".pdf"))
        fig.savefig(paths[1], bbox_inches=bbox)
    plt.close(fig)
    return paths


def _draw_panel(fig, key, run, ax=None, subplot=None):
    if key == "f":
        ax = ax or fig.add_subplot(*(subplot or (1, 1, 1)), projection="3d")
        plot_trajectory(ax, run)
        return ax
    ax = ax or fig.add_subplot(*(subplot or (1, 1, 1)))
    if key == "a":
        plot_image(ax, run.path("initial.png"), PANEL_TITLES["a"])
    elif key == "b":
        plot_image(ax, run.path("desired.png"), PANEL_TITLES["b"])
    elif key == "c":
        plot_feature_errors(ax, run)
    elif key == "d":
        plot_velocity(ax, run)
    elif key == "e":
        plot_pose(ax, run)
    return ax


def write_panels(run, out_dir, pdf=True):
    """fig2a..fig2f, each as PNG (and PDF). Returns the paths written."""
    paths = []
    with plt.rc_context(STYLE):
        for key in "abcdef":
            size = (3.4, 3.2) if key == "f" else PANEL_SIZE
            fig = plt.figure(figsize=size)
            _draw_panel(fig, key, run)
            if key == "f":  # room for the 3D axis labels, which tight bbox does not see
                fig.subplots_adjust(left=0.0, right=0.88, bottom=0.04, top=0.92)
            paths += _save(fig, out_dir, PANEL_FILES[key], pdf, tight=key != "f")
    return paths


def write_fig2(run, out_dir, pdf=True, stem="fig2"):
    """The composed figure, laid out like the paper's Fig. 2 (2 x 3): (a) (b) (c) / (d) (e) (f)."""
    with plt.rc_context(STYLE):
        fig = plt.figure(figsize=(11, 6.4))
        for k, key in enumerate("abcdef"):
            _draw_panel(fig, key, run, subplot=(2, 3, k + 1))
        s = run.summary
        pe = s.get("final_pose_error", {})
        fig.suptitle(
            f"{run.name}: {s.get('status', '?')} after {s.get('iterations', '?')} iterations, "
            f"final error {pe.get('translation_norm_mm', float('nan')):.3f} mm, "
            f"{pe.get('rotation_norm_deg', float('nan')):.4f} deg", fontsize=10)
        fig.tight_layout(w_pad=2.5)
        return _save(fig, out_dir, stem, pdf)


def _depth_mm(path):
    """A depth frame (16-bit PNG in millimetres, 0 where nothing is seen) in mm, NaN for none."""
    d = np.asarray(mpimg.imread(path), dtype=float)
    if d.ndim == 3:
        d = d[..., 0]
    mm = np.round(d * 65535.0)
    return np.where(mm > 0, mm, np.nan)


def write_montage(run, out_dir, n=6, stem="montage"):
    """Frames I (top row) and |I - I*| (second row) at n iterations spread over the run (denser
    early), the last column the final image; with depth frames (output.depth_frames) a third row,
    the metric depth as a colour map on one scale for every column, in millimetres."""
    frames = dict(run.frames("frame"))
    diffs = dict(run.frames("diff"))
    depths = dict(run.frames("depth"))
    its = sorted(frames)
    picks = []
    if its:
        # Quadratic spacing: most of the motion happens early in an exponential decrease.
        u = np.linspace(0, 1, min(n - 1, len(its))) ** 2
        idx = np.unique((u * (len(its) - 1)).round().astype(int))
        picks = [(its[i], frames[its[i]], diffs.get(its[i])) for i in idx]
    final_it = int(run.summary.get("iterations", 0))
    if os.path.exists(run.path("final.png")):
        picks.append((final_it, run.path("final.png"), run.path("final_diff.png")))
    if not picks:
        return []
    depth = {it: _depth_mm(depths[it]) for it, _, _ in picks if it in depths}
    finite = [d[np.isfinite(d)] for d in depth.values() if np.isfinite(d).any()]
    lo, hi = (min(f.min() for f in finite), max(f.max() for f in finite)) if finite else (0, 1)
    with plt.rc_context(STYLE):
        cols, rows = len(picks), 3 if depth else 2
        fig, axes = plt.subplots(rows, cols, figsize=(1.9 * cols, 1.65 * rows), squeeze=False)
        shown = None
        for j, (it, fp, dp) in enumerate(picks):
            last = j == cols - 1 and fp == run.path("final.png")
            for i, (p, what) in enumerate(((fp, r"$I$"), (dp, r"$|I - I^*|$"))):
                ax = axes[i, j]
                ax.set_xticks([])
                ax.set_yticks([])
                ax.grid(False)
                if p and os.path.exists(p):
                    img = mpimg.imread(p)
                    if img.ndim == 3:
                        img = img[..., :3].mean(axis=2)
                    ax.imshow(img, cmap="gray", vmin=0, vmax=1)
                if i == 0:
                    ax.set_title(("final, " if last else "") + f"iteration {it}")
                if j == 0:
                    ax.set_ylabel(what)
            if depth:
                ax = axes[2, j]
                ax.set_xticks([])
                ax.set_yticks([])
                ax.grid(False)
                if it in depth:
                    shown = ax.imshow(depth[it], cmap="viridis", vmin=lo, vmax=hi)
                if j == 0:
                    ax.set_ylabel("Z (mm)")
        fig.tight_layout(pad=0.4)
        if shown is not None:
            # The scale in the last column's depth cell (the final image has no depth frame),
            # else beside it.
            last = axes[2, -1]
            if picks[-1][0] not in depth:
                last.axis("off")
                cax = last.inset_axes([0.06, 0.08, 0.1, 0.84])
                cax.grid(False)
                fig.colorbar(shown, cax=cax, label="Z (mm)")
            else:
                last.grid(False)
                fig.colorbar(shown, ax=last, fraction=0.08, pad=0.02)
        path = os.path.join(out_dir, stem + ".png")
        fig.savefig(path, dpi=150)
        plt.close(fig)
        return [path]
