"""The tables and values of docs/3d_scenes.md's campaigns (scripts/results renders them from
scripts/3d_scenes_template.md): every law on the non-planar targets, from
  docs/relief_sweep/  pmvs campaign scenarios/campaigns/relief_sweep.yaml (the relief at 0-20 % of
                      Z*, and the plane shape), summary.json and results.csv
  docs/scenes_3d/     pmvs campaign scenarios/campaigns/scenes_3d.yaml (blocks, folds, cylinder)
  docs/worlds_3d/     pmvs campaign scenarios/campaigns/worlds_3d.yaml (the torus world)
  docs/rgbd_3d/       pmvs campaign scenarios/campaigns/rgbd_3d.yaml (dom under the RGB-D faults)
  docs/relief_gantry/ pmvs campaign scenarios/campaigns/relief_gantry.yaml (the relief, gantry)
and, through scripts/results_scenes_gantry_variants.py, the other scenes on the gantry and the
other law variants on every scene, through scripts/results_rgbd.py, every law under the RGB-D
faults, through scripts/results_200_poses.py, the scenes from 200 poses, and through
scripts/results_gantry_lag.py, the gantry's lag on the fold.
A variant's scene and depth model are read from its `set` in the campaign's config, never from its
name. Medians are of the successes, as summary.json gives them."""
import json
import os
import subprocess

import results_200_poses as r200  # these import this module back, inside functions only
import results_gantry_lag as lag
import results_rgbd as rgbd
import results_scenes_gantry_variants as more

RELIEF = "docs/relief_sweep"
SCENES = "docs/scenes_3d"
WORLDS = "docs/worlds_3d"
RGBD = "docs/rgbd_3d"
GANTRY = "docs/relief_gantry"
CD_RESULTS = "docs/convergence_domain/results.csv"
DEPTHS = ["plane", "desired", "current"]
POSE_KEYS = ("dT_x_m", "dT_y_m", "dT_z_m", "dR_x_deg", "dR_y_deg", "dR_z_deg")


def pmvs_laws(root):
    """The law variants of the registry, in its order: `pmvs laws --json`'s records (name, law,
    sets, description; control/law_variants.h), from $PMVS or build/pmvs."""
    pmvs = os.environ.get("PMVS") or os.path.join(root, "build", "pmvs")
    if not os.access(pmvs, os.X_OK):
        raise SystemExit("scripts/results: no pmvs binary at %s (build it, or set PMVS)" % pmvs)
    out = subprocess.run([pmvs, "laws", "--json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def load_campaigns(root, read_csv, read_json, folders):
    """{key: summary.json, key_rows: results.csv} of each (key, folder) whose folder exists."""
    data = {}
    for key, folder in folders:
        if os.path.exists(os.path.join(root, folder, "summary.json")):
            data[key] = read_json(folder + "/summary.json")
            data[key + "_rows"] = read_csv(folder + "/results.csv")
    return data


def load(root, read_csv, read_json):
    """The two campaigns, as scripts/results' data keys (absent folders are left out)."""
    data = load_campaigns(root, read_csv, read_json,
                          (("relief", RELIEF), ("scenes", SCENES), ("worlds", WORLDS),
                           ("rgbd", RGBD), ("gantry", GANTRY)))
    data.update(more.load(root, read_csv, read_json))
    data.update(rgbd.load(root, read_csv, read_json))
    data.update(r200.load(root, read_csv, read_json))
    data.update(lag.load(root, read_csv, read_json))
    return data


def settings(campaign, variant):
    """{key: value} of a variant's `set` (after the campaign's own)."""
    out = {}
    sets = list(campaign["config"].get("set", []))
    for v in campaign["config"]["variants"]:
        if v["name"] == variant:
            sets += v.get("set", [])
    for s in sets:
        k, _, val = s.partition("=")
        out[k] = val
    return out


def zstar_m(root):
    """desired.depth_m of the campaigns' base scenario (scenarios/paper_sim_6dof.yaml)."""
    with open(os.path.join(root, "scenarios", "paper_sim_6dof.yaml")) as f:
        text = f.read()
    block = text.split("\ndesired:", 1)[1]
    return float(block.split("depth_m:", 1)[1].split()[0])


def scene_of(campaign, variant, zstar):
    """(sort key, label) of a variant's scene."""
    s = settings(campaign, variant)
    if "worlds/" in s.get("scene", ""):
        return (6, 0), "world `%s`" % os.path.basename(s["scene"])
    kind = s.get("target.shape.kind", "plane")
    if kind == "plane":
        return (0, -1.0), "plane shape"
    if kind == "relief":
        a = float(s["target.shape.amplitude_m"])
        return (1, a), "relief %g %% (%g m)" % (round(100 * a / zstar, 3), a)
    if kind == "blocks":
        return (2, 0), "blocks, step %s m" % s["target.shape.step_m"]
    if kind == "fold":
        return (3, -float(s["target.shape.angle_deg"])), "fold %s deg" % s["target.shape.angle_deg"]
    if kind == "cylinder":
        return (4, 0), "cylinder, R %s m" % s["target.shape.radius_m"]
    return (5, 0), kind


def depth_of(campaign, variant):
    return settings(campaign, variant).get("servo.depth", "plane")


def grid(data, key, zstar):
    """(scenes in order, laws, {(scene, law, depth): by_law entry})."""
    c = data[key]
    cells, order = {}, {}
    for e in c["by_law"]:
        sk, scene = scene_of(c, e["variant"], zstar)
        order[scene] = sk
        cells[(scene, e["law"], depth_of(c, e["variant"]))] = e
    return sorted(order, key=order.get), c["config"]["laws"], cells


def cell(e):
    if e is None:
        return "-"
    if not e["successes"]:
        return "%d/%d" % (e["successes"], e["runs"])
    return "%d/%d, %.2g mm, %g" % (e["successes"], e["runs"], e["median_final_translation_mm"],
                                   e["median_iterations"])


def table_grid(data, key, zstar, markdown):
    """Rows law x depth, a column per scene: successes/runs, the successes' median final
    translation error and median iterations."""
    scenes, laws, cells = grid(data, key, zstar)
    rows = []
    for law in laws:
        for depth in DEPTHS:
            if any((s, law, depth) in cells for s in scenes):
                rows.append([law, "`%s`" % depth] + [cell(cells.get((s, law, depth)))
                                                     for s in scenes])
    cols = [("law", lambda r: r[0]), ("servo.depth", lambda r: r[1])]
    cols += [(s, (lambda i: lambda r: r[i])(i + 2)) for i, s in enumerate(scenes)]
    return markdown(cols, rows)


def rank(e):
    """The better run group: more successes, then the smaller median error."""
    err = e["median_final_translation_mm"] if e["successes"] else float("inf")
    return (-e["successes"], err)


def diff_text(cells, scene, laws, depth):
    """The laws whose successes differ between `depth` and `plane` on a scene."""
    parts = []
    for law in laws:
        a, b = cells.get((scene, law, depth)), cells.get((scene, law, "plane"))
        if a and b and a["successes"] != b["successes"]:
            parts.append("%s %+d" % (law, a["successes"] - b["successes"]))
    return ", ".join(parts) or "none"


def table_summary(data, zstar, markdown):
    """Per scene: the best law and depth, every law's successes summed per depth, and the laws
    that current and desired change against plane."""
    rows = []
    for key in ("relief", "scenes", "worlds"):
        scenes, laws, cells = grid(data, key, zstar)
        for s in scenes:
            mine = {k: e for k, e in cells.items() if k[0] == s}
            best = min(rank(e) for e in mine.values())
            winners = sorted(k for k, e in mine.items() if rank(e) == best)
            e = mine[winners[0]]
            by_law = {}
            for k in winners:
                by_law.setdefault(k[1], []).append(k[2])
            won = "; ".join("%s (%s)" % (law, ", ".join("`%s`" % d for d in DEPTHS if d in ds))
                            for law, ds in by_law.items())
            sums = []
            for depth in DEPTHS:
                es = [mine[(s, l, depth)] for l in laws if (s, l, depth) in mine]
                sums.append("%d/%d" % (sum(x["successes"] for x in es), sum(x["runs"] for x in es))
                            if es else "-")
            has = {d for (_, _, d) in mine}
            failed = {}
            for x in mine.values():
                for status, n in x["statuses"].items():
                    failed[status] = failed.get(status, 0) + n
            for x in mine.values():  # a run that arrives too far off fails with its status
                failed["(arrived, too far)"] = failed.get("(arrived, too far)", 0) - x["successes"]
            for status in ("converged", "settled"):
                failed["(arrived, too far)"] += failed.pop(status, 0)
            rows.append([s, "%s: %s" % (won, cell(e))] + sums + [
                diff_text(cells, s, laws, "current") if "current" in has else "-",
                diff_text(cells, s, laws, "desired") if "desired" in has else "-",
                ", ".join("%s %d" % kv for kv in sorted(failed.items()) if kv[1]) or "none"])
    cols = [("scene", lambda r: r[0]), ("best (law, depth): successes, median error, iterations",
                                        lambda r: r[1])]
    cols += [("all laws, `%s`" % d, (lambda i: lambda r: r[i])(i + 2)) for i, d in enumerate(DEPTHS)]
    cols += [("`current` against `plane`", lambda r: r[5]),
             ("`desired` against `plane`", lambda r: r[6]),
             ("the failures' statuses, all laws and depths", lambda r: r[7])]
    return markdown(cols, rows)


def rows_by(data, key):
    """{(variant, law, pose): row}."""
    return {(r["variant"], r["law"], r["pose"]): r for r in data[key + "_rows"]}


def flat_pairs(data):
    """[(law, depth, [(plane-shape row, relief-0 row)])]: the relief at amplitude 0 against the
    plane shape, pose for pose, for each depth both ran."""
    c = data["relief"]
    by = rows_by(data, "relief")
    flat, zero = {}, {}
    for v in c["config"]["variants"]:
        s = settings(c, v["name"])
        kind, depth = s.get("target.shape.kind", "plane"), s.get("servo.depth", "plane")
        if kind == "plane":
            flat[depth] = v["name"]
        elif kind == "relief" and float(s["target.shape.amplitude_m"]) == 0:
            zero[depth] = v["name"]
    out = []
    for law in c["config"]["laws"]:
        for depth in DEPTHS:
            if depth in flat and depth in zero:
                pairs = [(r, by[(zero[depth], law, r["pose"])])
                         for (v, l, _), r in sorted(by.items(), key=lambda kv: int(kv[0][2]))
                         if v == flat[depth] and l == law and (zero[depth], law, r["pose"]) in by]
                out.append((law, depth, pairs))
    return out


def median(xs):
    xs = sorted(xs)
    if not xs:
        return float("nan")
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def run_text(r):
    return "%s (%s), %s mm, %s frames" % (r["status"], r["stop_rule"], r["final_translation_mm"],
                                          r["iterations"])


def table_flat_pairs(data, markdown):
    """Per law and depth: successes on each surface, the poses with the same verdict, the median
    final errors of the poses both succeeded from, and the frames."""
    rows = []
    for law, depth, pairs in flat_pairs(data):
        ok = [(f, z) for f, z in pairs if f["success"] == "1" and z["success"] == "1"]
        rows.append([law, "`%s`" % depth,
                     "%d/%d" % (sum(f["success"] == "1" for f, _ in pairs), len(pairs)),
                     "%d/%d" % (sum(z["success"] == "1" for _, z in pairs), len(pairs)),
                     "%d/%d" % (sum(f["success"] == z["success"] for f, z in pairs), len(pairs)),
                     "%.3g / %.3g" % (median(float(f["final_translation_mm"]) for f, _ in ok),
                                      median(float(z["final_translation_mm"]) for _, z in ok)),
                     "%d / %d" % (sum(int(f["iterations"]) for f, _ in pairs),
                                  sum(int(z["iterations"]) for _, z in pairs))])
    cols = [(h, (lambda i: lambda r: r[i])(i)) for i, h in enumerate(
        ["law", "servo.depth", "plane shape", "relief at 0", "same verdict",
         "median final error of both successes, mm (plane shape / relief 0)",
         "frames (plane shape / relief 0)"])]
    return markdown(cols, rows)


def table_flat_differences(data, markdown):
    """Every pose whose verdict differs between the plane shape and the relief at 0."""
    rows = [(law, depth, f, z) for law, depth, pairs in flat_pairs(data) for f, z in pairs
            if f["success"] != z["success"]]
    cols = [("law", lambda r: r[0]), ("servo.depth", lambda r: "`%s`" % r[1]),
            ("pose", lambda r: r[2]["pose"]),
            ("\\|dT\\| mm, \\|dR\\| deg", lambda r: "%s, %s" % (r[2]["dT_norm_mm"], r[2]["dR_norm_deg"])),
            ("plane shape", lambda r: run_text(r[2])), ("relief at 0", lambda r: run_text(r[3]))]
    return markdown(cols, rows) if rows else "No pose differs."


SAME = ("status", "success", "final_translation_mm", "final_rotation_deg", "iterations")


def current_same(data, law_filter):
    """(rows whose `current` run equals the `plane` run of the same scene, law and pose in every
    column of SAME, rows compared) over both campaigns, for the laws law_filter accepts."""
    same = n = 0
    for key in ("relief", "scenes"):
        c = data[key]
        scene = {v["name"]: scene_of(c, v["name"], 1.0)[1] for v in c["config"]["variants"]}
        plane = {(scene[r["variant"]], r["law"], r["pose"]): r for r in data[key + "_rows"]
                 if depth_of(c, r["variant"]) == "plane"}
        for r in data[key + "_rows"]:
            if depth_of(c, r["variant"]) != "current" or not law_filter(r["law"]):
                continue
            p = plane.get((scene[r["variant"]], r["law"], r["pose"]))
            if p:
                n += 1
                same += all(p[k] == r[k] for k in SAME)
    return same, n


def values(data, root, read_csv):
    v = {}
    for key in ("relief", "scenes", "worlds", "rgbd", "gantry"):
        c = data[key]
        v["%s_runs" % key] = "%d" % c["runs_done"]
        v["%s_run_wall_s" % key] = "%.0f" % c["sum_of_run_wall_s"]
        v["%s_variants" % key] = "%d" % len(c["config"]["variants"])
        for e in c["by_law"]:  # by variant name: unique over both campaigns
            name = "%s_%s" % (e["variant"], e["law"])
            v[name + "_successes"] = "%d/%d" % (e["successes"], e["runs"])
            v[name + "_error_mm"] = ("%.2g mm" % e["median_final_translation_mm"]
                                     if e["successes"] else "-")
    sampler = data["relief"]["config"]["sampler"]
    v["poses"] = "%d" % (sampler["shells"] * sampler["per_shell"])
    v["per_shell"] = "%d" % sampler["per_shell"]
    same, n = current_same(data, lambda law: law != "dom")
    v["current_same_others"] = "%d of %d" % (same, n)
    same, n = current_same(data, lambda law: law == "dom")
    v["current_same_dom"] = "%d of %d" % (same, n)
    # The sweep's poses that are also convergence_domain's (the same dT and dR, as run).
    cd = {tuple(r[k] for k in POSE_KEYS) for r in read_csv(CD_RESULTS)}
    poses = {r["pose"]: tuple(r[k] for k in POSE_KEYS) for r in data["relief_rows"]}
    shared = sorted(int(p) for p, q in poses.items() if q in cd)
    v["poses_shared"] = "%d of %d" % (len(shared), len(poses))
    v["poses_shared_ids"] = ", ".join("%d" % p for p in shared) or "none"
    # hybrid against moments from the same poses, on the relief from 5 % of Z* with `desired`.
    c = data["relief"]
    big = {x["name"] for x in c["config"]["variants"]
           if scene_of(c, x["name"], zstar_m(root))[0] >= (1, 0.05 * zstar_m(root) - 1e-9)
           and depth_of(c, x["name"]) == "desired"}
    by = rows_by(data, "relief")
    keys = [k for k in by if k[0] in big and k[1] == "moments"]
    v["hybrid_as_moments"] = "%d of %d" % (
        sum(by[k]["success"] == by[(k[0], "hybrid", k[2])]["success"] for k in keys), len(keys))
    # Per scene (a variant's name without its depth), the most successes that any law under any
    # depth gains or loses against the same law on the plane shape with `plane`.
    flat = {e["law"]: e["successes"] for e in data["relief"]["by_law"]
            if e["variant"] == "flat_plane"}
    most = {}
    for key in ("relief", "scenes"):
        for e in data[key]["by_law"]:
            scene = e["variant"].rsplit("_", 1)[0]
            most[scene] = max(most.get(scene, 0), abs(e["successes"] - flat[e["law"]]))
    for scene, n in most.items():
        v["most_off_flat_" + scene] = "%d" % n
    # The gantry's verdicts against the free camera's (relief_sweep) from the same poses, and the
    # causes the counterfactual attribution gives the gantry's failures.
    sweep = rows_by(data, "relief")
    same = n = 0
    causes = {}
    for r in data["gantry_rows"]:
        f = sweep.get((r["variant"], r["law"], r["pose"]))
        if f:
            n += 1
            same += f["success"] == r["success"]
        if r["success"] != "1":
            causes[r["cause"]] = causes.get(r["cause"], 0) + 1
    v["gantry_same_as_free"] = "%d of %d" % (same, n)
    v["gantry_causes"] = ", ".join("%s %d" % kv for kv in sorted(causes.items()))
    pairs = [x for _, _, ps in flat_pairs(data) for x in ps]
    v["flat_same"] = "%d of %d" % (sum(f["success"] == z["success"] for f, z in pairs), len(pairs))
    v.update(more.values(data, zstar_m(root)))
    v.update(rgbd.values(data, zstar_m(root)))
    v.update(r200.values(data, zstar_m(root)))
    v.update(lag.values(data))
    return v


def table_rgbd(data, zstar, markdown):
    """Per scene and depth-sensor setting (perturbations.depth_sensor of the variant's set, none
    for the clean render): each law's successes, median error and iterations."""
    c = data["rgbd"]
    rows = []
    for e in sorted(c["by_law"], key=lambda e: scene_of(c, e["variant"], zstar)[0]):
        sensor = settings(c, e["variant"]).get("perturbations.depth_sensor", "")
        rows.append([scene_of(c, e["variant"], zstar)[1], e["law"],
                     "`%s`" % sensor.strip('"') if sensor else "clean", cell(e)])
    cols = [(h, (lambda i: lambda r: r[i])(i)) for i, h in enumerate(
        ["scene", "law", "perturbations.depth_sensor", "successes, median error, iterations"])]
    return markdown(cols, rows)


def tables(markdown, root):
    zstar = zstar_m(root)
    return {
        "relief_sweep": lambda d: table_grid(d, "relief", zstar, markdown),
        "scenes_3d": lambda d: table_grid(d, "scenes", zstar, markdown),
        "shapes_summary": lambda d: table_summary(d, zstar, markdown),
        "relief_flat_pairs": lambda d: table_flat_pairs(d, markdown),
        "relief_flat_differences": lambda d: table_flat_differences(d, markdown),
        "worlds_3d": lambda d: table_grid(d, "worlds", zstar, markdown),
        "rgbd_3d": lambda d: table_rgbd(d, zstar, markdown),
        "relief_gantry": lambda d: table_grid(d, "gantry", zstar, markdown),
        **more.tables(markdown, zstar),
        **rgbd.tables(markdown, zstar),
        **r200.tables(markdown, zstar),
        **lag.tables(markdown),
    }
