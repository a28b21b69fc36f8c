#!/bin/bash
# The provenance checker itself (scripts/provenance check, docs/results.md "Results that cannot go
# stale"), on a tree laid out like the repository's docs/ in a temporary folder: a committed results
# folder copied as it is passes; the same folder with one recorded fingerprint entry changed, and a
# results.csv without a provenance.json, make it fail, each named, and the current one not named.
# Usage: provenance_check_test.sh SOURCE_DIR PMVS
set -euo pipefail
src=$1 pmvs=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
good=docs/convergence_domain
mkdir -p "$tmp/docs/current" "$tmp/docs/stale" "$tmp/docs/unrecorded"
cp "$src/$good/provenance.json" "$src/$good/results.csv" "$tmp/docs/current/"
cp "$src/$good/results.csv" "$tmp/docs/stale/"
cp "$src/$good/results.csv" "$tmp/docs/unrecorded/"
# One recorded entry's hash changed: what results made by other code would carry.
/usr/bin/python3 - "$src/$good/provenance.json" "$tmp/docs/stale/provenance.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
entry = sorted(p["depends_on"])[0]
p["depends_on"][entry] = "%016x" % (int(p["depends_on"][entry], 16) ^ 1)
json.dump(p, open(sys.argv[2], "w"), indent=2)
print(entry)
PY
rc=0
/usr/bin/python3 "$src/scripts/provenance" check --pmvs "$pmvs" --root "$tmp" >"$tmp/out" 2>"$tmp/err" || rc=$?
cat "$tmp/err"
fail() { echo "provenance_check_test: $*" >&2; exit 1; }
[ "$rc" = 1 ] || fail "expected exit 1 with a stale and an unrecorded folder, got $rc"
grep -q "^  docs/stale: .* was [0-9a-f]*" "$tmp/err" || fail "the stale folder is not named"
grep -q "^  docs/unrecorded: results.csv without a provenance.json" "$tmp/err" || fail "the unrecorded folder is not named"
! grep -q "^  docs/current" "$tmp/err" || fail "the current folder was named stale"
# Without the two bad folders it passes.
rm -r "$tmp/docs/stale" "$tmp/docs/unrecorded"
/usr/bin/python3 "$src/scripts/provenance" check --pmvs "$pmvs" --root "$tmp" || fail "the current folder alone did not pass"
echo "provenance_check_test: ok"
