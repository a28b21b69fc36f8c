#!/usr/bin/python3
"""Success rate against the relief's amplitude (% of Z*), one colour per law, from a relief_sweep
campaign folder (scenarios/campaigns/relief_sweep.yaml; committed: docs/relief_sweep/): left,
servo.depth plane (dashed) over current (a wide pale line); right, desired (dotted) with plane
(dashed, faint) again. The amplitudes are evenly spaced categories; the plane shape's successes are the markers
left of them (plane: x, current: +). The laws' points are set a little apart along the axis so
that equal rates stay visible.
Writes DIR/success_vs_amplitude.png.
Usage: /usr/bin/python3 scripts/relief_plot.py [DIR]   (default docs/relief_sweep)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import results_shapes  # noqa: E402
from pmvs_report import campaign  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Line style, width and opacity per depth: current is a wide pale band under plane's dashes, so
# that the two stay visible where they coincide (every law but dom: docs/3d_scenes.md).
STYLE = {"plane": ("--", 1.4, 1.0), "current": ("-", 4.0, 0.45), "desired": (":", 2.0, 1.0)}


def curves(summary, zstar):
    """{(law, depth): [(amplitude % of Z*, success rate)]} of the relief, sorted by amplitude, and
    {(law, depth): rate} of the plane shape."""
    relief, flat = {}, {}
    for e in summary["by_law"]:
        s = results_shapes.settings(summary, e["variant"])
        depth = s.get("servo.depth", "plane")
        if s.get("target.shape.kind") == "relief":
            a = 100 * float(s["target.shape.amplitude_m"]) / zstar
            relief.setdefault((e["law"], depth), []).append((a, e["success_rate"]))
        elif s.get("target.shape.kind", "plane") == "plane":
            flat[(e["law"], depth)] = e["success_rate"]
    return {k: sorted(v) for k, v in relief.items()}, flat


def plot(ax, relief, flat, laws, depths, faint, title, runs):
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    amps = sorted({a for pts in relief.values() for a, _ in pts})
    for i, law in enumerate(laws):
        dx = 0.05 * (i - (len(laws) - 1) / 2)
        colour = colours[i % len(colours)]
        for depth in sorted(depths, key=lambda d: -STYLE[d][1]):  # the widest first, below
            pts = relief.get((law, depth))
            style, width, alpha = STYLE[depth]
            if pts:
                ax.plot([amps.index(a) + dx for a, _ in pts], [r for _, r in pts], style,
                        marker="o", ms=4, lw=width, color=colour,
                        alpha=0.3 if depth in faint else alpha,
                        label="%s, %s" % (law, depth) if depth not in faint else None)
            if (law, depth) in flat and depth not in faint:
                ax.plot([-1 + dx], [flat[(law, depth)]], "x" if depth == "plane" else "+",
                        color=colour, ms=7)
    ax.axvline(-0.5, color="gray", lw=0.6)
    ax.set_xticks(range(-1, len(amps)))
    ax.set_xticklabels(["plane\nshape"] + ["%g %%" % a for a in amps])
    ax.set_xlim(-1.4, len(amps) - 0.6)
    ax.set_ylim(-0.05, 1.05)
    ax.set_xlabel("relief amplitude (% of Z*)")
    ax.set_ylabel("success rate (%d poses a point)" % runs)
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)


def write(folder):
    c = campaign.load_campaign(folder)
    zstar = results_shapes.zstar_m(ROOT)
    relief, flat = curves(c.summary, zstar)
    laws = c.summary["config"]["laws"]
    runs = c.summary["by_law"][0]["runs"]
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(13, 5), sharey=True)
    plot(ax, relief, flat, laws, ["plane", "current"], (),
         "servo.depth plane (dashed) over current (wide, pale)", runs)
    plot(ax2, relief, flat, laws, ["plane", "desired"], ("plane",),
         "servo.depth desired (dotted); plane (dashed, faint)", runs)
    fig.suptitle("%s: success vs relief amplitude, free camera, Z* = %g m" % (
        c.summary["campaign"], zstar), fontsize=11)
    fig.tight_layout()
    out = os.path.join(c.dir, "success_vs_amplitude.png")
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out


def main(argv):
    if len(argv) > 2:
        print("usage: relief_plot.py [DIR]", file=sys.stderr)
        return 2
    print(write(argv[1] if len(argv) == 2 else os.path.join(ROOT, "docs", "relief_sweep")))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
