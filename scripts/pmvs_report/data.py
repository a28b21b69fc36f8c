"""Reading a pmvs run directory: summary.json, log.csv and frames/."""
import csv
import glob
import json
import os
import re

import numpy as np


class Run:
    """One run directory. `log` maps a log.csv column name to a numpy array (float where the
    column is numeric, str otherwise)."""

    def __init__(self, run_dir):
        self.dir = os.path.abspath(run_dir)
        with open(os.path.join(self.dir, "summary.json")) as f:
            self.summary = json.load(f)
        self.log = read_log(os.path.join(self.dir, "log.csv"))
        self.feature_names = list(self.summary.get("feature_names", []))
        if not self.feature_names:
            self.feature_names = [c[2:] for c in self.log if c.startswith("e_")]

    @property
    def name(self):
        return self.summary.get("scenario", {}).get("name", os.path.basename(self.dir))

    @property
    def iterations(self):
        return self.log.get("iteration", np.zeros(0))

    def path(self, *parts):
        return os.path.join(self.dir, *parts)

    def frames(self, stem):
        """[(iteration, path)] of frames/<stem>_NNNNN.png, sorted by iteration."""
        out = []
        for p in glob.glob(self.path("frames", stem + "_*.png")):
            m = re.search(r"_(\d+)\.png$", p)
            if m:
                out.append((int(m.group(1)), p))
        return sorted(out)

    def has(self, *cols):
        return all(c in self.log and len(self.log[c]) for c in cols)


def read_log(path):
    if not os.path.exists(path):
        return {}
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header, body = rows[0], [r for r in rows[1:] if len(r) == len(rows[0])]
    cols = {}
    for j, name in enumerate(header):
        raw = [r[j] for r in body]
        try:
            cols[name] = np.array([float(v) if v != "" else np.nan for v in raw])
        except ValueError:
            cols[name] = np.array(raw, dtype=object)
    return cols


def load_run(run_dir):
    return Run(run_dir)
