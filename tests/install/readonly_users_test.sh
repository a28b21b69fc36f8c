#!/usr/bin/env bash
# ctest install.readonly_users: an installed pmvs that nobody may write into, used by two ordinary
# users at the same time (docs/install.md, "A read-only install"). `cmake --install` into a
# temporary prefix, chmod -R a-w, then, as root, each session (readonly_user_session.sh) runs
# with root's rights dropped (setpriv) as nobody and as a second uid with no account, each in a
# folder of its own with HOME and TMPDIR inside it; not as root it says skipped (exit 77). After
# both: the share folder is byte for byte what cmake --install wrote, nothing in the prefix
# changed, both TMPDIRs are empty, no .pmvs_* or MUJOCO_LOG.TXT file exists anywhere under the
# test's folder, the users wrote nothing in /tmp, /var/tmp or /dev/shm outside it, and the two
# users' default runs wrote the same log.csv.
#   tests/install/readonly_users_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$(cd "$1" && pwd) build=$(cd "$2" && pwd)
here=$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")
tmp=$(mktemp -d /tmp/pmvs_readonly_test.XXXXXX)
trap 'chmod -R u+w "$tmp"; rm -rf "$tmp"' EXIT
chmod 755 "$tmp"
# What the users run, where they can read it (the source tree may be private to its owner).
mkdir "$tmp/bin"
cp "$here/readonly_user_session.sh" "$here/readonly_python.py" "$here/arrived.py" \
  "$src/examples/python/moments_law.py" "$tmp/bin/"
chmod -R a+rX,a-w "$tmp/bin"
prefix=$tmp/prefix share=$tmp/prefix/share/pmvs
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log"
# Every path with its type and size, then every file's SHA-256.
contents() { (cd "$1" && find . -printf '%y %p %s\n' | LC_ALL=C sort &&
              find . -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum); }
contents "$share" >"$tmp/share.installed"
chmod -R a-w "$prefix"
find "$prefix" -printf '%M %p %s\n' | LC_ALL=C sort >"$tmp/prefix.before"

# A user's folder: work/ (the user's working folder), home/, tmp/.
users=()
if [ "$(id -u)" = 0 ]; then
  command -v setpriv >/dev/null || { echo "install.readonly_users: no setpriv to drop root" >&2; exit 1; }
  users=(65534:65534 64999:64999)  # nobody, and a uid with no account at all
else
  # Two users of one prefix need two uids: without root this is not the test, so it says skipped
  # (ctest's SKIP_RETURN_CODE 77) rather than pass in a weaker form.
  echo "install.readonly_users: skipped: needs root to run the sessions as two other uids"
  exit 77
fi
session() {  # index role
  local ids=${users[$1]} dir=$tmp/user$1
  mkdir -p "$dir/work" "$dir/home" "$dir/tmp"
  local run=()
  if [ "$(id -u)" = 0 ]; then
    chown -R "$ids" "$dir"
    run=(setpriv --reuid="${ids%:*}" --regid="${ids#*:}" --clear-groups)
  fi
  chmod 700 "$dir"
  (cd "$dir/work" && "${run[@]}" env -i PATH=/usr/bin:/bin HOME="$dir/home" TMPDIR="$dir/tmp" \
     LP_NUM_THREADS="${LP_NUM_THREADS:-1}" bash "$tmp/bin/readonly_user_session.sh" "$prefix" \
     "$2") >"$dir/session.log" 2>&1
}
t0=$(date +%s)
session 0 full & first=$!
session 1 second & second=$!
rc=0
wait "$first" || rc=1
wait "$second" || rc=1
for i in 0 1; do echo "--- user $i (${users[$i]}):"; cat "$tmp/user$i/session.log"; done
[ "$rc" = 0 ] || { echo "install.readonly_users: a session failed (above)" >&2; exit 1; }
echo "both sessions: $(( $(date +%s) - t0 )) s"

fail() { echo "install.readonly_users: $*" >&2; exit 1; }
contents "$share" | cmp -s - "$tmp/share.installed" || {
  contents "$share" | diff "$tmp/share.installed" - >&2; fail "the share folder changed"; }
find "$prefix" -printf '%M %p %s\n' | LC_ALL=C sort | cmp -s - "$tmp/prefix.before" ||
  fail "the prefix changed"
for i in 0 1; do
  [ -z "$(ls -A "$tmp/user$i/tmp")" ] || { ls -lA "$tmp/user$i/tmp" >&2; fail "user $i's TMPDIR is not empty"; }
done
left=$(find "$tmp" \( -name '.pmvs_*' -o -name MUJOCO_LOG.TXT \) -print)
[ -z "$left" ] || fail "left behind: $left"
if [ "$(id -u)" = 0 ]; then
  # Outside its folder a dropped user can write only where everybody may: nothing of theirs there
  # since the test began (other runs of the install tests, in /tmp/pmvs_*test.*, aside).
  stray=$(find /tmp /var/tmp /dev/shm -path '/tmp/pmvs_*test.*' -prune -o \
            \( -user 65534 -o -user 64999 \) -newer "$tmp/share.installed" -print 2>/dev/null || true)
  [ -z "$stray" ] || fail "the users wrote outside their folders: $stray"
fi
cmp "$tmp/user0/work/default/log.csv" "$tmp/user1/work/default/log.csv" ||
  fail "the two users' default runs differ"
for i in 0 1; do  # the user's own (caches of the libraries), shown, not judged
  echo "user $i's HOME holds: $(cd "$tmp/user$i/home" && find . -mindepth 1 -maxdepth 3 | LC_ALL=C sort | tr '\n' ' ')"
done
echo "share folder unchanged ($(grep -c '^f ' "$tmp/share.installed") files), TMPDIRs empty," \
  "no .pmvs_* or MUJOCO_LOG.TXT, the two default runs alike"
echo "install.readonly_users: ok"
