#!/usr/bin/env bash
# ctest install.python_module: the Python module installed by cmake --install into
# <prefix>/lib/python3/dist-packages (docs/python.md), its prefix moved after the install, imports
# from there, names neither the source nor the build tree, and runs the default scenario with the
# scene of the moved prefix's share folder (found from the module's own folder).
#   tests/install/python_module_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$(cd "$1" && pwd) build=$(cd "$2" && pwd)
. "$(dirname "${BASH_SOURCE[0]}")/moved_prefix.sh" python_install_test
site=$prefix/lib/python3/dist-packages
ls "$site"/pmvs.*.so >/dev/null
[ ! -e "$site/pmvs-share-dir" ] || { echo "the build tree's marker was installed" >&2; exit 1; }
if grep -lF -e "$src" -e "$build" "$site"/pmvs.*.so; then
  echo "install.python_module: the installed module names the source or build tree" >&2
  exit 1
fi
mkdir "$tmp/work"
cd "$tmp/work"
env -u PMVS_SHARE_DIR PYTHONPATH="$site" /usr/bin/python3 - "$prefix" <<'PY'
import json, os, sys
import pmvs
prefix = sys.argv[1]
assert os.path.dirname(pmvs.__file__) == prefix + "/lib/python3/dist-packages", pmvs.__file__
r = pmvs.run(out="run", set=["camera.width=160", "camera.height=120", "servo.max_iterations=5"])
assert r.summary["iterations"] == 5, r.summary["status"]
text = json.dumps(r.summary)
assert prefix + "/share/pmvs/models/scene_plane.xml" in text, "the scene is not the installed one"
print("installed, moved module: run", r.summary["status"], "from", prefix)
PY
echo "install.python_module: ok"
