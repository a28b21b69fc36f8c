"""docs/3d_scenes.md's tables of the scenes from 200 poses (scripts/results renders them, through
scripts/results_shapes.py), each law against the same scene, depth and law from the 15-pose
campaigns (relief_sweep, scenes_3d, worlds_3d):
  docs/relief_200/   pmvs campaign scenarios/campaigns/relief_200.yaml (the relief at 10 %)
  docs/scenes_200/   pmvs campaign scenarios/campaigns/scenes_200.yaml (blocks, fold 120 deg,
                     cylinder, the torus world)
  docs/mild_200/     pmvs campaign scenarios/campaigns/mild_200.yaml (the relief at 5 %, the fold
                     at 150 deg)
  docs/plane_200/    pmvs campaign scenarios/campaigns/plane_200.yaml (the relief at 10 % and the
                     fold at 120 deg under servo.depth plane, against the two above pose for pose)
  docs/gantry_200/   pmvs campaign scenarios/campaigns/gantry_200.yaml (relief_200 on the gantry)"""

import results_shapes as rs
from results_stats import paired

CAMPAIGNS = {"relief_200": ("docs/relief_200", ["relief"]),
             "scenes_200": ("docs/scenes_200", ["scenes", "worlds"]),
             "mild_200": ("docs/mild_200", ["relief", "scenes"]),
             "plane_200": ("docs/plane_200", []),
             "gantry_200": ("docs/gantry_200", [])}


def load(root, read_csv, read_json):
    return rs.load_campaigns(root, read_csv, read_json,
                             [(key, folder) for key, (folder, _) in CAMPAIGNS.items()])


def values(data, zstar):
    v = {}
    for key in CAMPAIGNS:
        if key in data:
            v[key + "_runs"] = "%d" % data[key]["runs_done"]
            v[key + "_run_wall_s"] = "%.0f" % data[key]["sum_of_run_wall_s"]
            for e in data[key]["by_law"]:
                v["%s_%s_%s_successes" % (key, e["variant"], e["law"])] = "%d/%d" % (
                    e["successes"], e["runs"])
    v["poses_200_same"] = "the same" if same_poses(data) else "NOT the same"
    if "gantry_200" in data and "relief_200" in data:
        free = {(r["law"], r["pose"]): r["success"] for r in data["relief_200_rows"]}
        rows = data["gantry_200_rows"]
        v["gantry_200_same_as_free"] = "%d of the %d" % (
            sum(free.get((r["law"], r["pose"])) == r["success"] for r in rows), len(rows))
    return v


def table(data, key, zstar, markdown):
    """Per scene and law: successes of 200 with the Wilson 95 % interval, median error and
    iterations; the 15-pose count of the same scene, depth and law; and whether that count's rate
    lies in the 200-pose interval."""
    c = data[key]
    small = {}
    for ref in CAMPAIGNS[key][1]:
        if ref not in data:
            continue
        for e in data[ref]["by_law"]:
            small[(rs.scene_of(data[ref], e["variant"], zstar)[1],
                   rs.depth_of(data[ref], e["variant"]), e["law"])] = e
    rows = []
    for e in sorted(c["by_law"], key=lambda e: rs.scene_of(c, e["variant"], zstar)[0]):
        scene = rs.scene_of(c, e["variant"], zstar)[1]
        s = small.get((scene, rs.depth_of(c, e["variant"]), e["law"]))
        lo, hi = e["wilson95"]
        rate = s["successes"] / s["runs"] if s else float("nan")
        rows.append([scene, e["law"], "%d/%d [%.2f, %.2f]" % (e["successes"], e["runs"], lo, hi),
                     rs.cell(e).split(", ", 1)[1] if e["successes"] else "-",
                     "%d/%d" % (s["successes"], s["runs"]) if s else "-",
                     "yes" if s and lo <= rate <= hi else "no"])
    heads = ["scene", "law", "200 poses: successes [Wilson 95 %]", "median error, iterations",
             "15 poses", "15-pose rate inside the interval"]
    if key == "relief_200":  # one scene: no scene column
        heads, rows = heads[1:], [r[1:] for r in rows]
    cols = [(h, (lambda i: lambda r: r[i])(i)) for i, h in enumerate(heads)]
    return markdown(cols, rows)


def table_plane(data, zstar, markdown):
    """Per scene and law: successes from 200 poses with servo.depth plane and with desired, and
    the poses where only one of them arrives, with the exact McNemar p. The two runs of a pose
    start from the same sampled displacement: the same sampler and seed."""
    c = data["plane_200"]
    desired = {}  # (scene, law) -> (rows, variant) of the desired-view runs
    for key in ("relief_200", "scenes_200"):
        for e in data[key]["by_law"]:
            if rs.depth_of(data[key], e["variant"]) == "desired":
                desired[(rs.scene_of(data[key], e["variant"], zstar)[1], e["law"])] = \
                    (data[key + "_rows"], e["variant"], e)
    rows = []
    for e in sorted(c["by_law"], key=lambda e: rs.scene_of(c, e["variant"], zstar)[0]):
        scene = rs.scene_of(c, e["variant"], zstar)[1]
        d_rows, d_variant, d = desired[(scene, e["law"])]
        only_plane, only_desired, p = paired(data["plane_200_rows"], e["law"], e["variant"],
                                             d_rows, e["law"], d_variant)
        rows.append([scene, e["law"], "%d/%d" % (e["successes"], e["runs"]),
                     "%d/%d" % (d["successes"], d["runs"]), "%d" % only_desired,
                     "%d" % only_plane, "%.2g" % p])
    heads = ["scene", "law", "`plane`", "`desired`", "poses only `desired` arrives from",
             "only `plane`", "McNemar p"]
    cols = [(h, (lambda i: lambda r: r[i])(i)) for i, h in enumerate(heads)]
    return markdown(cols, rows)


def table_gantry(data, markdown):
    """Per law: successes from 200 poses on the gantry with the Wilson 95 % interval, on the free
    camera (relief_200), the poses whose verdict is the free camera's, and the gantry's failure
    causes (counterfactual: re-run on the free camera)."""
    c = data["gantry_200"]
    free = {(r["law"], r["pose"]): r["success"] for r in data["relief_200_rows"]}
    free_n = {e["law"]: e for e in data["relief_200"]["by_law"]}
    rows = []
    for e in c["by_law"]:
        lo, hi = e["wilson95"]
        mine = [r for r in data["gantry_200_rows"] if r["law"] == e["law"]]
        same = sum(free.get((r["law"], r["pose"])) == r["success"] for r in mine)
        causes = ", ".join("%s %d" % kv for kv in sorted(e["failure_causes"].items())) or "-"
        f = free_n[e["law"]]
        rows.append([e["law"], "%d/%d [%.2f, %.2f]" % (e["successes"], e["runs"], lo, hi),
                     "%d/%d" % (f["successes"], f["runs"]), "%d of %d" % (same, len(mine)),
                     causes])
    heads = ["law", "gantry: successes [Wilson 95 %]", "free camera (relief_200)",
             "verdict as the free camera's", "the gantry's failures by cause"]
    cols = [(h, (lambda i: lambda r: r[i])(i)) for i, h in enumerate(heads)]
    return markdown(cols, rows)


def same_poses(data):
    """Whether every pose of the 200-pose campaigns is the same displacement in each."""
    keys = ("dT_x_m", "dT_y_m", "dT_z_m", "dR_x_deg", "dR_y_deg", "dR_z_deg")
    seen = {}
    for key in CAMPAIGNS:
        for r in data.get(key + "_rows", []):
            if seen.setdefault(r["pose"], tuple(r[k] for k in keys)) != tuple(r[k] for k in keys):
                return False
    return True


def tables(markdown, zstar):
    t = {key: (lambda k: lambda d: table(d, k, zstar, markdown))(key)
         for key in ("relief_200", "scenes_200", "mild_200")}
    t["plane_200"] = lambda d: table_plane(d, zstar, markdown)
    t["gantry_200"] = lambda d: table_gantry(d, markdown)
    return t
