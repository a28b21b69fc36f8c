#!/usr/bin/python3
"""Plots of a campaign folder (pmvs campaign / campaign-merge): DIR/success_vs_displacement.png.

Left: success rate per shell (Wilson 95 % bars) against the shell's displacement magnitude, one
line per law (and variant). Right: every run's final translation error against its initial |dT|.
Usage: /usr/bin/python3 scripts/campaign_plot.py DIR
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) != 2:
        print("usage: campaign_plot.py DIR", file=sys.stderr)
        return 2
    d = argv[1]
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(d, "results.csv")) as f:
        rows = list(csv.DictReader(f))

    groups = {}
    for s in summary["by_law_shell"]:
        groups.setdefault((s["law"], s["variant"]), []).append(s)
    variants = {v for (_, v) in groups}
    label = (lambda l, v: l) if len(variants) == 1 else (lambda l, v: f"{l} / {v}")

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.8))
    ticks, ticklabels = [], []
    for (law, var), shells in groups.items():
        xs, ys, lo, hi = [], [], [], []
        for s in sorted(shells, key=lambda s: s["shell"]):
            if not s["runs"]:
                continue
            x = 0.5 * (s["translation_mm"][0] + s["translation_mm"][1])
            xs.append(x)
            ys.append(s["success_rate"])
            lo.append(max(0.0, s["success_rate"] - s["wilson95"][0]))
            hi.append(max(0.0, s["wilson95"][1] - s["success_rate"]))
            if x not in ticks:
                ticks.append(x)
                ticklabels.append("%.0f-%.0f mm\n%.0f-%.0f deg" % (*s["translation_mm"], *s["rotation_deg"]))
        ax.errorbar(xs, ys, yerr=[lo, hi], marker="o", capsize=3, label=label(law, var))
    ax.set_xticks(ticks)
    ax.set_xticklabels(ticklabels, fontsize=7)
    ax.set_ylim(-0.05, 1.05)
    ax.set_xlabel("shell: initial |dT| and |dR|")
    ax.set_ylabel("success rate (Wilson 95 %)")
    ax.set_title("%s: success vs displacement" % summary["campaign"], fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)

    for (law, var) in groups:
        sel = [r for r in rows if r["law"] == law and r["variant"] == var]
        for ok, marker in (("1", "o"), ("0", "x")):
            pts = [(float(r["dT_norm_mm"]), float(r["final_translation_mm"])) for r in sel
                   if r["success"] == ok and math.isfinite(float(r["final_translation_mm"]))]
            if pts:
                ax2.scatter([p[0] for p in pts], [max(p[1], 1e-4) for p in pts], marker=marker, s=18,
                            label="%s, %s" % (label(law, var), "success" if ok == "1" else "failure"))
    ax2.axhline(summary["success_criterion"]["translation_mm"], color="gray", ls="--", lw=0.8)
    ax2.set_yscale("log")
    ax2.set_xlabel("initial |dT| (mm)")
    ax2.set_ylabel("final translation error (mm)")
    ax2.set_title(summary["success_criterion"]["text"], fontsize=7)
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=7)
    fig.tight_layout()
    out = os.path.join(d, "success_vs_displacement.png")
    fig.savefig(out, dpi=110)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
