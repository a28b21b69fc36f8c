"""report.html: summary table, figures, montage and video of one run, images referenced
relative to report/ (the page lives there). A small script writes the number of images that
failed to load into #image-check (tests/gl/report_test.cc reads it with headless Chromium)."""
import datetime
import html
import json
import os


def _fmt(v):
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    if isinstance(v, dict):
        return json.dumps(v)
    return str(v)


# The block of servo whose `gain` is the law's lambda (scenarios/README.md, "servo"); the hybrid
# law's is its moment phase's.
GAIN_BLOCK = {"moments": "moments", "hybrid": "moments", "weighted_moments": "weighted",
              "luminance": "luminance", "pgm": "pgm", "dom": "dom"}


def law_gain(servo):
    """The run's law's gain from the scenario's servo block (a runtime law: the moments law's)."""
    return servo.get(GAIN_BLOCK.get(servo.get("law"), "moments"), {}).get("gain")


def summary_rows(summary):
    """(key, value) rows for the table: status, iterations, errors, timing, key scenario values."""
    s = summary
    pe = s.get("final_pose_error", {})
    sc = s.get("scenario", {})
    servo, cam = sc.get("servo", {}), sc.get("camera", {})
    rows = [
        ("status", s.get("status")),
        ("message", s.get("message") or "-"),
        ("iterations", s.get("iterations")),
        ("simulated time (s)", s.get("sim_time_s")),
        ("final translation error (mm)", pe.get("translation_mm")),
        ("final translation error norm (mm)", pe.get("translation_norm_mm")),
        ("final rotation error, theta-u (deg)", pe.get("rotation_deg")),
        ("final rotation error norm (deg)", pe.get("rotation_norm_deg")),
        ("final feature error norm", s.get("final_feature_error_norm")),
        ("features", s.get("feature_names")),
        ("frames touching the border", s.get("border_touch_frames")),
    ]
    for k, v in s.get("timing", {}).items():
        if k != "note":
            rows.append((f"timing: {k} (median)", v))
    rows += [
        ("scenario", sc.get("name")),
        ("description", sc.get("description")),
        ("law / interaction", f"{servo.get('law')} / {s.get('interaction')}"),
        ("gain", law_gain(servo)),
        ("tolerance", servo.get("tolerance")),
        ("max iterations", servo.get("max_iterations")),
        ("initial pose (translation m, rotation deg)",
         f"{_fmt(sc.get('initial', {}).get('translation_m'))}, "
         f"{_fmt(sc.get('initial', {}).get('rotation_deg'))}"),
        ("desired pose", _fmt(sc.get("desired"))),
        ("camera (px, fovy deg, Hz)",
         f"{cam.get('width')} x {cam.get('height')}, {cam.get('fovy_deg')}, {cam.get('rate_hz')}"),
        ("texture", sc.get("texture")),
        ("intrinsics", s.get("intrinsics")),
        ("GL", s.get("gl")),
        ("pmvs / MuJoCo", f"{s.get('versions', {}).get('pmvs')} / "
                          f"{s.get('versions', {}).get('mujoco')}"),
    ]
    return rows


CSS = """
body { font-family: sans-serif; max-width: 1200px; margin: 1em auto; padding: 0 1em; }
table { border-collapse: collapse; font-size: 0.9em; }
td, th { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; vertical-align: top; }
td.k { background: #f4f4f4; white-space: nowrap; }
.status-converged { color: #080; font-weight: bold; }
.status-other { color: #b00; font-weight: bold; }
.panels { display: grid; grid-template-columns: repeat(3, 1fr); gap: 0.8em; }
.panels figure { margin: 0; } img { max-width: 100%; }
figcaption { font-size: 0.85em; color: #444; }
#image-check { font-size: 0.8em; color: #888; }
"""

CHECK_JS = """
function pmvsImageCheck() {
  var imgs = document.images, broken = 0;
  for (var i = 0; i < imgs.length; i++)
    if (!imgs[i].complete || imgs[i].naturalWidth === 0) broken++;
  var el = document.getElementById('image-check');
  el.setAttribute('data-images', imgs.length);
  el.setAttribute('data-broken', broken);
  el.textContent = 'images loaded: ' + (imgs.length - broken) + '/' + imgs.length +
                   '; broken=' + broken;
}
window.addEventListener('load', pmvsImageCheck);
"""


def write_html(run, report_dir, files, title=None):
    """files: names relative to report_dir (the figures, montage, video) that exist."""
    e = html.escape
    s = run.summary
    title = title or f"pmvs run report: {run.name}"
    have = set(files)
    out = ["<!DOCTYPE html>", "<html><head><meta charset='utf-8'>", f"<title>{e(title)}</title>",
           f"<style>{CSS}</style></head><body>", f"<h1>{e(title)}</h1>",
           f"<p>Run directory: <code>{e(run.dir)}</code>; report written "
           f"{datetime.datetime.now().isoformat(timespec='seconds')}.</p>"]
    out.append("<h2>Summary</h2><table>")
    for k, v in summary_rows(s):
        cls = ""
        if k == "status":
            cls = " class='status-converged'" if v == "converged" else " class='status-other'"
        out.append(f"<tr><td class='k'>{e(k)}</td><td{cls}>{e(_fmt(v))}</td></tr>")
    out.append("</table>")
    if "fig2.png" in have:
        pdf = " (<a href='fig2.pdf'>PDF</a>)" if "fig2.pdf" in have else ""
        out.append(f"<h2>Fig. 2{pdf}</h2><img src='fig2.png' alt='Fig. 2'>")
    panels = [f for f in files if f.startswith("fig2") and f.endswith(".png") and f != "fig2.png"]
    if panels:
        out.append("<h2>Panels</h2><div class='panels'>")
        for f in panels:
            stem = f[:-4]
            pdf = f" (<a href='{e(stem)}.pdf'>PDF</a>)" if stem + ".pdf" in have else ""
            out.append(f"<figure><img src='{e(f)}' alt='{e(stem)}'>"
                       f"<figcaption>{e(stem)}{pdf}</figcaption></figure>")
        out.append("</div>")
    if "montage.png" in have:
        depth = ", depth" if run.frames("depth") else ""
        out.append(f"<h2>Frames, |I - I*|{depth}</h2><img src='montage.png' alt='montage'>")
    if "run.mp4" in have:
        out.append("<h2>Video</h2><video src='run.mp4' controls muted loop preload='metadata' "
                   "style='max-width:100%'>run.mp4</video>")
    else:
        out.append("<p>No video: run with <code>pmvs run --video</code> to render the overview "
                   "camera.</p>")
    out.append("<p id='image-check' data-broken='unknown'>images not checked yet</p>")
    out.append(f"<script>{CHECK_JS}</script></body></html>")
    path = os.path.join(report_dir, "report.html")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")
    return path
