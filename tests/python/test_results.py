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


def test_convergence_table_counts_come_from_the_summary():
    data = R.load()
    table = R.table_convergence(data).split("\n")
    laws = data["cd"]["config"]["laws"]
    assert table[0].split(" | ")[1:] == laws[:-1] + [laws[-1] + " |"]
    first = next(s for s in data["cd"]["by_law_shell"] if s["shell"] == 0 and s["law"] == laws[0])
    assert table[2].split(" | ")[1].startswith("%d/%d [" % (first["successes"], first["runs"]))
    shells = {s["shell"] for s in data["cd"]["by_law_shell"]}
    assert len(table) == 2 + len(shells) + len(R.CD_ROWS)


def test_every_robustness_row_is_in_the_table():
    data = R.load()
    table = R.table_robustness(data)
    for r in data["robustness"]:
        assert "| `%s` | " % r["scenario"] in table


def test_values_substitute_and_unknown_names_fail():
    data = R.load()
    out = R.render("moments: {{value cd_moments_rate}}\n\n{{table border}}", data)
    assert out.startswith("moments: %.3f\n\n| law |" % R.by_law(data)["moments"]["success_rate"])
    with pytest.raises(SystemExit):
        R.render("{{value no_such_value}}", data)
    with pytest.raises(SystemExit):
        R.render("{{table no_such_table}}", data)
