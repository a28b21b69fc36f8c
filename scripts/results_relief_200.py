"""docs/3d_scenes.md's table of the relief at 10 % of Z* from 200 poses (scripts/results renders
it, through scripts/results_shapes.py), against the same scene, depth and law from relief_sweep's
15 poses:
  docs/relief_200/   pmvs campaign scenarios/campaigns/relief_200.yaml"""
import os

import results_shapes as rs

FOLDER = "docs/relief_200"


def load(root, read_csv, read_json):
    data = {}
    if os.path.exists(os.path.join(root, FOLDER, "summary.json")):
        data["relief_200"] = read_json(FOLDER + "/summary.json")
    return data


def values(data, zstar):
    if "relief_200" not in data:
        return {}
    c = data["relief_200"]
    return {"relief_200_runs": "%d" % c["runs_done"],
            "relief_200_run_wall_s": "%.0f" % c["sum_of_run_wall_s"]}


def table(data, zstar, markdown):
    """Per law: successes of 200 with the Wilson 95 % interval, median error and iterations; the
    15-pose count of relief_sweep (same scene and depth); and whether that count's rate lies in
    the 200-pose interval."""
    c, sweep = data["relief_200"], data["relief"]
    small = {}
    for e in sweep["by_law"]:
        small[(rs.scene_of(sweep, e["variant"], zstar)[1], rs.depth_of(sweep, e["variant"]),
               e["law"])] = e
    rows = []
    for e in c["by_law"]:
        key = (rs.scene_of(c, e["variant"], zstar)[1], rs.depth_of(c, e["variant"]), e["law"])
        lo, hi = e["wilson95"]
        s = small.get(key)
        rate = s["successes"] / s["runs"] if s else float("nan")
        rows.append([e["law"], "%d/%d [%.2f, %.2f]" % (e["successes"], e["runs"], lo, hi),
                     rs.cell(e).split(", ", 1)[1] if e["successes"] else "-",
                     "%d/%d" % (s["successes"], s["runs"]) if s else "-",
                     "yes" if s and lo <= rate <= hi else "no"])
    cols = [(h, (lambda i: lambda r: r[i])(i)) for i, h in enumerate(
        ["law", "200 poses: successes [Wilson 95 %]", "median error, iterations",
         "15 poses (relief_sweep)", "15-pose rate inside the interval"])]
    return markdown(cols, rows)


def tables(markdown, zstar):
    return {"relief_200": lambda d: table(d, zstar, markdown)}
