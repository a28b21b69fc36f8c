#!/bin/bash
# stray_writes_test.sh WRAPPER SOURCE_DIR: the check of tests/support/stray_writes.sh can fail. A
# write into the TMPDIR it gives passes; a write into /tmp, into HOME, or into the account's home
# under another HOME fails naming the path; a test's own failure is kept; and none of these
# writes reaches the real /tmp or home. Exit 77 (skipped) where the check cannot run.
set -u
w=$1
src=$2
if ! unshare --mount --propagation private true 2>/dev/null; then
  echo "[  SKIPPED ] no private mount namespace (needs root or CAP_SYS_ADMIN)"
  exit 77
fi
case "$(readlink -f "$src")/" in /tmp/*)
  echo "[  SKIPPED ] the sources are under /tmp, which the check would hide"
  exit 77 ;;
esac
fail=0
probe=pmvs_stray_probe_$$
real_home=$(getent passwd "$(id -u)" | cut -d: -f6)
expect_flagged() {  # NAME PATH COMMAND: COMMAND must fail the check, naming PATH
  local out rc
  out=$("$w" "$src" /bin/sh -c "$3" 2>&1)
  rc=$?
  if [ "$rc" -eq 0 ] || ! grep -qF "  $2" <<<"$out"; then
    echo "FAIL: $1: exit $rc, output: $out"
    fail=1
  fi
}
"$w" "$src" /bin/sh -c 'mkdir "$TMPDIR/d" && touch "$TMPDIR/d/f"' || { echo "FAIL: a write into TMPDIR is flagged"; fail=1; }
expect_flagged "a file in /tmp" "/tmp/$probe" "touch /tmp/$probe"
expect_flagged "a folder in HOME" "$HOME/.cache" "mkdir -p \"\$HOME/.cache/$probe\""
case "$(readlink -f "$src")/" in
  "$(readlink -f "$real_home")"/*) ;;  # the home is not covered (stray_writes.sh)
  *) expect_flagged "the account's home" "$real_home/$probe" "HOME=/nonexistent; touch $real_home/$probe" ;;
esac
"$w" "$src" /bin/sh -c 'exit 3'
[ $? -eq 3 ] || { echo "FAIL: a test's own exit code is not kept"; fail=1; }
for p in "/tmp/$probe" "$HOME/.cache/$probe" "$real_home/$probe"; do
  [ -e "$p" ] && { echo "FAIL: $p reached the real folder"; rm -rf "$p"; fail=1; }
done
[ "$fail" -eq 0 ] && echo "stray_writes.sh flags writes into /tmp and HOME, and only those"
exit "$fail"
