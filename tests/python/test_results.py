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
