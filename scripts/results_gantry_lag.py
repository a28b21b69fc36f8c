"""docs/3d_scenes.md's table of why luminance and the hybrid law stall on the gantry on the fold at
120 deg with servo.depth plane (scripts/results renders it, through scripts/results_shapes.py):
  docs/gantry_lag/   pmvs campaign scenarios/campaigns/gantry_lag.yaml
Each variant is described by its `set`: the luminance gain, the robot, physics.timestep (the
camera's one-step delay on the gantry) and robot.servo_stiffness (the servos' time constant,
docs/robot_models.md, "The servos' lag"). Its gain-30 gantry runs are compared row for row with
scenes_gantry's, which they repeat."""
import statistics

import results_shapes as rs

FOLDER = "docs/gantry_lag"
# The scenario's physics.timestep and robot.servo_stiffness defaults, and the z slide's M / kv in
# models/gantry.xml at stiffness 1 (docs/robot_models.md, "The servos' lag").
TIMESTEP, STIFFNESS, TAU_MS = 0.002, 1.0, 3.4


def load(root, read_csv, read_json):
    return rs.load_campaigns(root, read_csv, read_json, (("gantry_lag", FOLDER),))


def describe(c, variant):
    s = rs.settings(c, variant)
    robot = s.get("robot.model", "gantry")
    gain = s.get("servo.luminance.gain", "?")
    if robot != "gantry":
        return [robot, gain, "-", "-"]
    h = float(s.get("physics.timestep", TIMESTEP))
    k = float(s.get("robot.servo_stiffness", STIFFNESS))
    return [robot, gain, "%g ms" % (1e3 * h), "%.2g ms" % (TAU_MS / k)]


def values(data):
    if "gantry_lag" not in data:
        return {}
    c = data["gantry_lag"]
    v = {"gantry_lag_runs": "%d" % c["runs_done"],
         "gantry_lag_run_wall_s": "%.0f" % c["sum_of_run_wall_s"]}
    for e in c["by_law"]:
        v["gantry_lag_%s_%s_successes" % (e["variant"], e["law"])] = "%d/%d" % (e["successes"],
                                                                                 e["runs"])
    # The gain-30 gantry runs against scenes_gantry's, the same scenario run for run.
    v["gantry_lag_same_as_scenes_gantry"] = "(scenes_gantry missing)"
    if "scenes_gantry_rows" in data:
        old = {(r["law"], r["pose"]): r for r in data["scenes_gantry_rows"]
               if rs.settings(data["scenes_gantry"], r["variant"]).get("target.shape.angle_deg")
               == "120" and rs.depth_of(data["scenes_gantry"], r["variant"]) == "plane"}
        same = n = 0
        for r in data["gantry_lag_rows"]:
            s = rs.settings(c, r["variant"])
            if s.get("robot.model", "gantry") != "gantry" or s.get("servo.luminance.gain") != "30" \
                    or "physics.timestep" in s or "robot.servo_stiffness" in s:
                continue
            o = old.get((r["law"], r["pose"]))
            n += 1
            same += o is not None and all(o[k] == r[k] for k in
                                          ("status", "final_translation_mm", "iterations"))
        v["gantry_lag_same_as_scenes_gantry"] = "%d of %d" % (same, n)
    return v


def table(data, markdown):
    """Per variant (robot, gain, delay, lag) and law: successes/runs, the successes' median final
    translation error, and the median of the runs' median twist-tracking errors."""
    c, rows_in = data["gantry_lag"], data["gantry_lag_rows"]
    laws = c["config"]["laws"]
    cells = {(e["variant"], e["law"]): e for e in c["by_law"]}
    rows = []
    for v in c["config"]["variants"]:
        row = describe(c, v["name"])
        for law in laws:
            e = cells[(v["name"], law)]
            track = [float(r["tracking_median"]) for r in rows_in
                     if r["variant"] == v["name"] and r["law"] == law
                     and r["tracking_median"] not in ("", "nan")]
            err = ", %.2g mm" % e["median_final_translation_mm"] if e["successes"] else ""
            row.append("%d/%d%s; tracking %s" % (e["successes"], e["runs"], err,
                                                "%.2g" % statistics.median(track) if track else "-"))
        rows.append(row)
    heads = ["robot", "luminance gain", "camera delay (physics.timestep)",
             "servo time constant (z slide)"] + laws
    cols = [(h, (lambda i: lambda r: r[i])(i)) for i, h in enumerate(heads)]
    return markdown(cols, rows)


def tables(markdown):
    return {"gantry_lag": lambda d: table(d, markdown)}
