#!/usr/bin/python3
"""scripts/report.py RUN_DIR [--no-video] [--no-pdf]: writes RUN_DIR/report/ for a pmvs run
(docs/report.md): the paper's Fig. 2 panels (PNG + PDF), fig2.png/.pdf, montage.png, run.mp4
(when the run was made with --video) and report.html. Needs matplotlib and numpy only (and
ffmpeg for the video). The pieces are importable: scripts/pmvs_report/."""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from pmvs_report import data, figures, html, video  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--no-video", action="store_true", help="skip run.mp4")
    ap.add_argument("--no-pdf", action="store_true", help="PNG only")
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args(argv)
    summary = os.path.join(a.run_dir, "summary.json")
    if not os.path.isdir(a.run_dir):
        print(f"report.py: no such run directory: {a.run_dir}", file=sys.stderr)
        return 2
    if not os.path.isfile(summary):
        print(f"report.py: no summary.json in the run directory: {summary}", file=sys.stderr)
        return 2
    t0 = time.time()
    run = data.load_run(a.run_dir)
    out = run.path("report")
    # Nothing is written through a link (docs/reliability.md, "Output folders").
    links = [out] if os.path.islink(out) else []
    if not links and os.path.isdir(out):
        links = [os.path.join(out, n) for n in sorted(os.listdir(out))
                 if os.path.islink(os.path.join(out, n))]
    if links:
        print(f"report.py: {links[0]}: is a symbolic link; the report writes no file through a link",
              file=sys.stderr)
        return 2
    os.makedirs(out, exist_ok=True)
    paths = []
    if run.has("iteration"):
        paths += figures.write_panels(run, out, pdf=not a.no_pdf)
        paths += figures.write_fig2(run, out, pdf=not a.no_pdf)
    else:
        print("report.py: log.csv is empty or missing: no plots", file=sys.stderr)
    paths += figures.write_montage(run, out)
    if not a.no_video:
        v = video.write_video(run, os.path.join(out, "run.mp4"))
        if v:
            paths.append(v)
    paths.append(html.write_html(run, out, [os.path.basename(p) for p in paths]))
    if not a.quiet:
        print(f"report: {len(paths)} files in {out}/ ({time.time() - t0:.1f} s); "
              f"open {os.path.join(out, 'report.html')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
