"""scripts/pmvs_report/html.py: report.html of one run."""
import html as htmllib
import os
import re

from pmvs_report import data, html


def test_summary_rows_carry_the_summary(run_dir):
    rows = dict(html.summary_rows(data.load_run(run_dir).summary))
    assert rows["status"] == "converged"
    assert rows["iterations"] == 40
    assert rows["final translation error norm (mm)"] == 0.0224
    assert rows["law / interaction"] == "moments / desired"
    assert rows["gain"] == 1
    assert rows["timing: render_ms (median)"] == 4.0


def test_fmt_rounds_floats_and_lists():
    assert html._fmt(0.123456789) == "0.123457"
    assert html._fmt([1.0, 2.5]) == "[1, 2.5]"
    assert html._fmt({"a": 1}) == '{"a": 1}'


def test_page_links_the_files_it_is_given_and_escapes_text(run_dir, tmp_path):
    run = data.load_run(run_dir)
    files = ["fig2.png", "fig2.pdf", "fig2a_initial.png", "fig2a_initial.pdf", "montage.png"]
    path = html.write_html(run, str(tmp_path), files)
    assert os.path.basename(path) == "report.html"
    page = open(path).read()
    assert sorted(re.findall(r"<img src='([^']+)'", page)) == sorted(
        ["fig2.png", "fig2a_initial.png", "montage.png"])
    assert "href='fig2a_initial.pdf'" in page
    assert "synthetic<&>" not in page and htmllib.escape("synthetic<&>") in page
    assert "class='status-converged'" in page
    assert "pmvs run --video" in page  # no run.mp4: the page says how to get one
    assert "id='image-check'" in page  # what tests/gl/report_test.cc reads in Chromium


def test_page_embeds_the_video_when_there_is_one(run_dir, tmp_path):
    run = data.load_run(run_dir)
    run.summary["status"] = "diverged"
    page = open(html.write_html(run, str(tmp_path), ["run.mp4"])).read()
    assert "<video src='run.mp4'" in page
    assert "class='status-other'" in page
