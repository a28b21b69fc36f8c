"""scripts/results: docs/results.md from the results files."""
import importlib.machinery
import importlib.util
import os

import pytest

from conftest import ROOT


def load_results_module():
    path = os.path.join(ROOT, "scripts", "results")
    loader = importlib.machinery.SourceFileLoader("pmvs_results", path)
    spec = importlib.util.spec_from_loader("pmvs_results", loader)
    mod = importlib.util.module_from_spec(spec)
    loader.exec_module(mod)
    return mod


R = load_results_module()


def test_markdown_escapes_bars_in_cells():
    t = R.markdown([("a", lambda r: r[0]), ("b", lambda r: r[1])], [("x|y", 2)])
    assert t.split("\n") == ["| a | b |", "|---|---|", "| x\\|y | 2 |"]


@pytest.mark.parametrize("variant", ["gantry", "free_camera"])
def test_convergence_table_counts_come_from_the_summary(variant):
    data = R.load()
    table = R.table_convergence(data, variant).split("\n")
    laws = data["cd"]["config"]["laws"]
    assert table[0].split(" | ")[1:] == laws[:-1] + [laws[-1] + " |"]
    first = next(s for s in data["cd"]["by_law_shell"]
                 if s["shell"] == 0 and s["law"] == laws[0] and s["variant"] == variant)
    assert table[2].split(" | ")[1].startswith("%d/%d [" % (first["successes"], first["runs"]))
    shells = {s["shell"] for s in data["cd"]["by_law_shell"]}
    assert len(table) == 2 + len(shells) + len(R.CD_ROWS)
    causes = R.by_law(data, variant)[laws[0]].get("failure_causes", {})
    assert table[-1].split(" | ")[1] == R.causes_text(causes)


def test_before_causes_count_every_failure_of_the_first_campaign():
    data = R.load()
    for law, e in R.by_law(data, None, "cd_before").items():
        counts = R.before_causes(e)
        assert sum(counts.values()) == e["runs"] - e["successes"], law
        if e["statuses"].get("joint_limit"):
            assert counts["robot"] == e["statuses"]["joint_limit"]


def test_every_robustness_row_is_in_the_tables():
    data = R.load()
    detail = R.table_robustness(data)
    laws = R.table_robustness_laws(data)
    header = laws.splitlines()[0]
    for r in data["robustness"]:
        assert "| `%s` | " % r["scenario"] in laws
        assert "| %s |" % r["law"] in header or "| %s" % r["law"] in header
        if r["law"] == "moments":
            assert "| `%s` | " % r["scenario"] in detail


def test_values_substitute_and_unknown_names_fail():
    data = R.load()
    out = R.render("moments: {{value cd_moments_gantry_rate}}\n\n{{table border}}", data)
    assert out.startswith("moments: %.3f\n\n| law |" %
                          R.by_law(data, "gantry")["moments"]["success_rate"])
    with pytest.raises(SystemExit):
        R.render("{{value no_such_value}}", data)
    with pytest.raises(SystemExit):
        R.render("{{table no_such_table}}", data)


@pytest.mark.parametrize("key", ["relief", "scenes"])
def test_shape_tables_counts_come_from_the_summaries(key):
    # docs/3d_scenes.md's tables (scripts/results_shapes.py): a row per law and depth, a column per
    # scene, each cell's successes/runs that scene's by_law entry.
    S = R.results_shapes
    data = R.load()
    zstar = S.zstar_m(R.ROOT)
    scenes, laws, cells = S.grid(data, key, zstar)
    lines = R.TABLES["relief_sweep" if key == "relief" else "scenes_3d"](data).split("\n")
    assert lines[0].split(" | ")[2:] == scenes[:-1] + [scenes[-1] + " |"]
    assert len(lines) == 2 + len({(l, d) for (_, l, d) in cells})
    for line in lines[2:]:
        parts = [p.strip() for p in line.strip("|").split("|")]
        law, depth = parts[0], parts[1].strip("`")
        for scene, text in zip(scenes, parts[2:]):
            e = cells.get((scene, law, depth))
            assert text == "-" if e is None else text.startswith(
                "%d/%d" % (e["successes"], e["runs"])), (law, depth, scene)


def test_the_relief_at_zero_is_paired_with_the_plane_shape_pose_for_pose():
    S = R.results_shapes
    data = R.load()
    poses = data["relief"]["config"]["sampler"]
    n = poses["shells"] * poses["per_shell"]
    pairs = S.flat_pairs(data)
    assert {(law, depth) for law, depth, _ in pairs} == {
        (law, depth) for law in data["relief"]["config"]["laws"] for depth in ("plane", "current")}
    for law, depth, ps in pairs:
        assert [f["pose"] for f, _ in ps] == [z["pose"] for _, z in ps] == [str(i) for i in range(n)]
        assert all((f["dT_x_m"], f["dR_z_deg"]) == (z["dT_x_m"], z["dR_z_deg"]) for f, z in ps)


def test_the_amplitude_plot_reads_every_relief_variant(tmp_path):
    # scripts/relief_plot.py: a curve per law and depth with a point per amplitude, the rates
    # summary.json's; the plane shape's rates apart; the PNG written into the folder it is given.
    import json
    import shutil
    import relief_plot
    S = R.results_shapes
    folder = os.path.join(ROOT, S.RELIEF)
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    relief, flat = relief_plot.curves(summary, S.zstar_m(ROOT))
    laws = summary["config"]["laws"]
    assert set(relief) == {(l, d) for l in laws for d in S.DEPTHS}
    assert set(flat) == {(l, d) for l in laws for d in ("plane", "current")}
    rate = {(e["law"], e["variant"]): e["success_rate"] for e in summary["by_law"]}
    for (law, depth), pts in relief.items():
        assert [a for a, _ in pts] == [0, 2, 5, 10, 20]
        assert [r for _, r in pts] == [rate[(law, "relief_%g_%s" % (a, depth))] for a, _ in pts]
    for name in ("summary.json", "results.csv"):
        shutil.copy(os.path.join(folder, name), tmp_path)
    out = relief_plot.write(str(tmp_path))
    assert out == os.path.join(str(tmp_path), "success_vs_amplitude.png") and os.path.getsize(out) > 0
