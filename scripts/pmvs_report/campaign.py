"""Plots of a campaign folder (pmvs campaign / campaign-merge): success rate against the initial
displacement, and every run's final error. Reads DIR/summary.json and DIR/results.csv (their
columns: scenarios/campaigns/README.md)."""
import csv
import json
import math
import os

import matplotlib.pyplot as plt


class Campaign:
    """One campaign folder: `summary` (summary.json) and `rows` (results.csv, one dict a run)."""

    def __init__(self, campaign_dir):
        self.dir = os.path.abspath(campaign_dir)
        with open(os.path.join(self.dir, "summary.json")) as f:
            self.summary = json.load(f)
        with open(os.path.join(self.dir, "results.csv"), newline="") as f:
            self.rows = list(csv.DictReader(f))

    def groups(self):
        """{(law, variant): [the by_law_shell entries of that law and variant]}, in file order."""
        out = {}
        for s in self.summary["by_law_shell"]:
            out.setdefault((s["law"], s["variant"]), []).append(s)
        return out

    def label(self, law, variant):
        """The law alone when the campaign has one variant, else "law / variant"."""
        variants = {v for (_, v) in self.groups()}
        return law if len(variants) == 1 else f"{law} / {variant}"


def load_campaign(campaign_dir):
    return Campaign(campaign_dir)


def shell_midpoint_mm(shell):
    return 0.5 * (shell["translation_mm"][0] + shell["translation_mm"][1])


def shell_tick(shell):
    return "%.0f-%.0f mm\n%.0f-%.0f deg" % (*shell["translation_mm"], *shell["rotation_deg"])


def success_points(shells):
    """(x, rate, below, above) per shell with runs, sorted by shell: x the midpoint of the shell's
    |dT| range, below/above the distances to the Wilson 95 % bounds (never negative)."""
    pts = []
    for s in sorted(shells, key=lambda s: s["shell"]):
        if not s["runs"]:
            continue
        rate = s["success_rate"]
        pts.append((shell_midpoint_mm(s), rate, max(0.0, rate - s["wilson95"][0]),
                    max(0.0, s["wilson95"][1] - rate)))
    return pts


def plot_success(ax, campaign):
    """Success rate per shell (Wilson 95 % bars) against the shell's displacement, one line per
    law (and variant)."""
    ticks, ticklabels = [], []
    for (law, var), shells in campaign.groups().items():
        pts = success_points(shells)
        ax.errorbar([p[0] for p in pts], [p[1] for p in pts],
                    yerr=[[p[2] for p in pts], [p[3] for p in pts]], marker="o", capsize=3,
                    label=campaign.label(law, var))
        for s in shells:
            if s["runs"] and shell_midpoint_mm(s) not in ticks:
                ticks.append(shell_midpoint_mm(s))
                ticklabels.append(shell_tick(s))
    ax.set_xticks(ticks)
    ax.set_xticklabels(ticklabels, fontsize=7)
    ax.set_ylim(-0.05, 1.05)
    ax.set_xlabel("shell: initial |dT| and |dR|")
    ax.set_ylabel("success rate (Wilson 95 %)")
    ax.set_title("%s: success vs displacement" % campaign.summary["campaign"], fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)


def final_errors(rows, law, variant, success):
    """[(initial |dT| mm, final translation error mm)] of the runs of one law and variant that
    did (success=True) or did not succeed, without the runs whose final error is not finite."""
    flag = "1" if success else "0"
    return [(float(r["dT_norm_mm"]), float(r["final_translation_mm"])) for r in rows
            if r["law"] == law and r["variant"] == variant and r["success"] == flag
            and math.isfinite(float(r["final_translation_mm"]))]


def plot_final_errors(ax, campaign):
    """Every run's final translation error (log scale) against its initial |dT|; the success
    threshold as a dashed line."""
    for (law, var) in campaign.groups():
        for ok, marker in ((True, "o"), (False, "x")):
            pts = final_errors(campaign.rows, law, var, ok)
            if pts:
                ax.scatter([p[0] for p in pts], [max(p[1], 1e-4) for p in pts], marker=marker,
                           s=18, label="%s, %s" % (campaign.label(law, var),
                                                   "success" if ok else "failure"))
    crit = campaign.summary["success_criterion"]
    ax.axhline(crit["translation_mm"], color="gray", ls="--", lw=0.8)
    ax.set_yscale("log")
    ax.set_xlabel("initial |dT| (mm)")
    ax.set_ylabel("final translation error (mm)")
    ax.set_title(crit["text"], fontsize=7)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)


def write_campaign_plots(campaign_dir, stem="success_vs_displacement"):
    """DIR/success_vs_displacement.png: the success plot beside the final errors. Returns the
    path."""
    c = load_campaign(campaign_dir)
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.8))
    plot_success(ax, c)
    plot_final_errors(ax2, c)
    fig.tight_layout()
    out = os.path.join(c.dir, stem + ".png")
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
