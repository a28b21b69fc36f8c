"""scripts/pmvs_report/campaign.py and scripts/campaign_plot.py: the plots of a campaign."""
import os
import subprocess
import sys

import matplotlib.image as mpimg
import matplotlib.pyplot as plt
import pytest

from conftest import ROOT
from pmvs_report import campaign


def test_success_points_are_shell_midpoints_with_wilson_bars(campaign_dir):
    c = campaign.load_campaign(campaign_dir)
    groups = c.groups()
    assert list(groups) == [("a", "nominal"), ("b", "nominal")]
    assert campaign.success_points(groups[("a", "nominal")]) == [
        (25.0, 0.75, pytest.approx(0.45), pytest.approx(0.2)),
        (75.0, 0.25, pytest.approx(0.2), pytest.approx(0.45))]
    # A shell without runs has no point.
    assert campaign.success_points(groups[("b", "nominal")]) == [(25.0, 1.0, 0.5, 0.0)]
    assert c.label("a", "nominal") == "a"  # one variant: the law alone


def test_final_errors_split_successes_and_drop_non_finite(campaign_dir):
    rows = campaign.load_campaign(campaign_dir).rows
    assert campaign.final_errors(rows, "a", "nominal", True) == [(20.0, 0.1)]
    assert campaign.final_errors(rows, "a", "nominal", False) == [(70.0, 30.0)]


def test_plot_success_draws_one_line_per_law(campaign_dir):
    c = campaign.load_campaign(campaign_dir)
    fig, ax = plt.subplots()
    campaign.plot_success(ax, c)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["a", "b"]
    assert list(ax.get_xticks()) == [25.0, 75.0]
    plt.close(fig)


def test_campaign_plot_script_writes_the_png(campaign_dir):
    out = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "campaign_plot.py"),
                          campaign_dir], capture_output=True, text=True, check=True)
    path = out.stdout.strip()
    assert path == os.path.join(campaign_dir, "success_vs_displacement.png")
    assert mpimg.imread(path).shape[:2] == (528, 1320)  # 12 x 4.8 in at 110 dpi


def test_campaign_plot_script_usage_error():
    out = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "campaign_plot.py")],
                         capture_output=True, text=True)
    assert out.returncode == 2 and "usage" in out.stderr
