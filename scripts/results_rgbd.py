"""docs/3d_scenes.md's table and values of the RGB-D camera's faults on every law through the
desired view's depth (scripts/results renders them, through scripts/results_shapes.py):
  docs/rgbd_desired_3d/   pmvs campaign scenarios/campaigns/rgbd_desired_3d.yaml
The clean rows are compared pose for pose with the free camera's campaigns under `desired`, by
(scene, depth, law, pose): a variant's scene and sensor are read from its `set`."""

import results_scenes_gantry_variants as more
import results_shapes as rs

FOLDER = "docs/rgbd_desired_3d"
SAME = ("status", "success", "final_translation_mm", "iterations")


def load(root, read_csv, read_json):
    return rs.load_campaigns(root, read_csv, read_json, (("rgbd_desired", FOLDER),))


def sensor_of(c, variant):
    s = rs.settings(c, variant).get("perturbations.depth_sensor", "")
    return s.strip('"')


def level_names(c):
    """{sensor setting: the variant name's last word} ("clean", "consumer", "poor")."""
    return {sensor_of(c, v["name"]): v["name"].rsplit("_", 1)[1] for v in c["config"]["variants"]}


def values(data, zstar):
    v = {}
    if "rgbd_desired" not in data:
        return v
    c = data["rgbd_desired"]
    v["rgbd_desired_runs"] = "%d" % c["runs_done"]
    v["rgbd_desired_run_wall_s"] = "%.0f" % c["sum_of_run_wall_s"]
    for e in c["by_law"]:
        v["rgbd_desired_%s_%s_successes" % (e["variant"], e["law"])] = "%d/%d" % (
            e["successes"], e["runs"])
    # The clean rows against the same scene, law and pose under `desired` in the scene campaigns.
    free = more.free_rows(data, zstar)
    same = n = 0
    for r in data["rgbd_desired_rows"]:
        if sensor_of(c, r["variant"]):
            continue
        k = (rs.scene_of(c, r["variant"], zstar)[1], rs.depth_of(c, r["variant"]), r["law"],
             r["pose"])
        if k in free:
            n += 1
            same += all(free[k][x] == r[x] for x in SAME)
    v["rgbd_desired_clean_same"] = "%d of %d" % (same, n)
    return v


def table(data, zstar, markdown):
    """Rows scene x sensor level, a column per law: successes/runs, median error, iterations."""
    c = data["rgbd_desired"]
    names = level_names(c)
    cells, order = {}, {}
    for e in c["by_law"]:
        sk, scene = rs.scene_of(c, e["variant"], zstar)
        level = names[sensor_of(c, e["variant"])]
        order[(scene, level)] = (sk, ["clean", "consumer", "poor"].index(level)
                                 if level in ("clean", "consumer", "poor") else 9)
        cells[(scene, level, e["law"])] = e
    laws = c["config"]["laws"]
    rows = [[scene, level] + [rs.cell(cells.get((scene, level, law))) for law in laws]
            for scene, level in sorted(order, key=order.get)]
    cols = [("scene", lambda r: r[0]), ("depth sensor", lambda r: r[1])]
    cols += [(law, (lambda i: lambda r: r[i])(i + 2)) for i, law in enumerate(laws)]
    return markdown(cols, rows)


def tables(markdown, zstar):
    return {"rgbd_desired_3d": lambda d: table(d, zstar, markdown)}
