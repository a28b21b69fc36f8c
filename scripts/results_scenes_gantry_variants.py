"""docs/3d_scenes.md's tables and values of the campaigns that widen the free camera's scene
campaigns (scripts/results renders them, through scripts/results_shapes.py):
  docs/scenes_gantry/     pmvs campaign scenarios/campaigns/scenes_gantry.yaml (the blocks, folds,
                          cylinder and torus world on the gantry)
  docs/law_variants_3d/   pmvs campaign scenarios/campaigns/law_variants_3d.yaml (pgm_fixed,
                          dom_tchebichef, dom_krawtchouk on every scene)
Verdicts are compared pose for pose with the free camera's campaigns, by (scene, depth, law, pose):
a variant's scene and depth are read from its `set`, never from its name."""

import results_shapes as rs

SCENES_GANTRY = "docs/scenes_gantry"
LAW_VARIANTS = "docs/law_variants_3d"
FREE = ("relief", "scenes", "worlds")  # results_shapes' keys of the free camera's campaigns


def load(root, read_csv, read_json):
    # Each law variant's law at its defaults (pmvs laws), which the other variants are compared to.
    data = {"law_of": {v["name"]: v["law"] for v in rs.pmvs_laws(root)}}
    data.update(rs.load_campaigns(root, read_csv, read_json, (("scenes_gantry", SCENES_GANTRY),
                                                               ("law_variants", LAW_VARIANTS))))
    return data


def keyed_rows(data, key, zstar):
    """{(scene label, depth, law, pose): row} of one campaign."""
    c = data[key]
    return {(rs.scene_of(c, r["variant"], zstar)[1], rs.depth_of(c, r["variant"]), r["law"],
             r["pose"]): r for r in data[key + "_rows"]}


def free_rows(data, zstar):
    out = {}
    for key in FREE:
        out.update(keyed_rows(data, key, zstar))
    return out


def values(data, zstar):
    v = {}
    for key in ("scenes_gantry", "law_variants"):
        if key not in data:
            continue
        c = data[key]
        v["%s_runs" % key] = "%d" % c["runs_done"]
        v["%s_run_wall_s" % key] = "%.0f" % c["sum_of_run_wall_s"]
        for e in c["by_law"]:
            name = "%s_%s_%s" % (key, e["variant"], e["law"])
            v[name + "_successes"] = "%d/%d" % (e["successes"], e["runs"])
    if "scenes_gantry" not in data:
        return v
    free = free_rows(data, zstar)
    # The gantry against the free camera from the same scene, depth, law and pose.
    same = n = 0
    causes, robot, statuses = {}, {}, {}
    for k, r in sorted(keyed_rows(data, "scenes_gantry", zstar).items()):
        f = free.get(k)
        if f:
            n += 1
            same += f["success"] == r["success"]
        if r["success"] != "1":
            causes[r["cause"]] = causes.get(r["cause"], 0) + 1
            if r["cause"] == "robot":  # per scene and depth, per law
                laws = robot.setdefault("%s, `%s`" % (k[0], k[1]), {})
                laws[k[2]] = laws.get(k[2], 0) + 1
                statuses[r["status"]] = statuses.get(r["status"], 0) + 1
    v["scenes_gantry_same_as_free"] = "%d of %d" % (same, n)
    v["scenes_gantry_causes"] = ", ".join("%s %d" % kv for kv in sorted(causes.items()))
    v["scenes_gantry_robot_runs"] = "; ".join(
        "%s: %s" % (scene, ", ".join("%s %d" % kv for kv in sorted(laws.items(), key=lambda kv: -kv[1])))
        for scene, laws in sorted(robot.items(), key=lambda kv: -sum(kv[1].values()))) or "none"
    v["scenes_gantry_robot_statuses"] = ", ".join("%s %d" % kv for kv in sorted(statuses.items()))
    return v


def table_variants(data, zstar, markdown):
    """Per scene and depth: each law variant's successes and median error, beside its default
    law's from the same poses (the free camera's campaigns), and the poses where they differ."""
    c = data["law_variants"]
    free = free_rows(data, zstar)
    mine = keyed_rows(data, "law_variants", zstar)
    order = {}
    cells = {}
    for e in c["by_law"]:
        sk, scene = rs.scene_of(c, e["variant"], zstar)
        order[scene] = sk
        cells[(scene, rs.depth_of(c, e["variant"]), e["law"])] = e
    rows = []
    for scene in sorted(order, key=order.get):
        for depth in rs.DEPTHS:
            row = [scene, "`%s`" % depth]
            for law in c["config"]["laws"]:
                e = cells.get((scene, depth, law))
                if e is None:
                    row.append("-")
                    continue
                base = data["law_of"][law]
                won = lost = ok_base = matched = 0
                for (s, d, l, pose), r in mine.items():
                    if (s, d, l) != (scene, depth, law):
                        continue
                    f = free.get((s, d, base, pose))
                    if f is None:
                        continue
                    matched += 1
                    ok_base += f["success"] == "1"
                    won += r["success"] == "1" and f["success"] != "1"
                    lost += r["success"] != "1" and f["success"] == "1"
                row.append("%s (%s: %d/%d; +%d/-%d)" % (rs.cell(e), base, ok_base, matched, won,
                                                          lost))
            rows.append(row)
    cols = [("scene", lambda r: r[0]), ("servo.depth", lambda r: r[1])]
    cols += [(law, (lambda i: lambda r: r[i])(i + 2)) for i, law in enumerate(c["config"]["laws"])]
    return markdown(cols, rows)


def tables(markdown, zstar):
    return {
        "scenes_gantry": lambda d: rs.table_grid(d, "scenes_gantry", zstar, markdown),
        "law_variants_3d": lambda d: table_variants(d, zstar, markdown),
    }
