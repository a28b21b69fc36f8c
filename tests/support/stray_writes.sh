#!/bin/bash
# stray_writes.sh SOURCE_DIR COMMAND...: runs COMMAND (a test) in a mount namespace of its own
# where /tmp and HOME are empty tmpfs, with TMPDIR a fresh folder in that /tmp; afterwards lists
# /tmp and HOME again and fails, naming each entry, if anything is there that was not there before,
# other than TMPDIR (removed first). The test's own verdict is kept when it failed.
# Other processes on the machine cannot write into these folders, so the check holds under
# `ctest -j` and beside other work (docs/reliability.md, "The suite's own writes").
# It needs a private mount namespace (root, or CAP_SYS_ADMIN); without one COMMAND runs as it is,
# and the ctest reliability.stray_write_check says "skipped".
set -u
source_dir=$1
shift
# Where the sources or the test are under /tmp, a tmpfs there would hide them.
under() { case "$(readlink -f "$1")/" in "$(readlink -f "$2")"/*) return 0 ;; esac; return 1; }
if [ -z "${PMVS_STRAY_INNER:-}" ]; then
  if ! under "$source_dir" /tmp && ! under "$1" /tmp &&
    unshare --mount --propagation private true 2>/dev/null; then
    PMVS_STRAY_INNER=1 exec unshare --mount --propagation private "$0" "$source_dir" "$@"
  fi
  exec "$@"
fi
unset PMVS_STRAY_INNER

home=${HOME:-}
mount -t tmpfs -o mode=1777 pmvs_stray_tmp /tmp || exit 1
# HOME is covered too, unless the sources or the test live under it (they would be hidden); then
# HOME is a fresh folder in the private /tmp, so a write there is still seen.
if [ -z "$home" ] || under "$source_dir" "$home" || under "$1" "$home"; then home=""; fi
if [ -n "$home" ] && [ -d "$home" ]; then
  mount -t tmpfs -o mode=0700 pmvs_stray_home "$home" || exit 1
else
  home=/tmp/home
  mkdir -m 0700 "$home"
  export HOME=$home
fi
export TMPDIR=/tmp/tmpdir
mkdir -m 0700 "$TMPDIR"
# Mesa, the GL library, keeps its compiled shaders under ~/.cache/mesa_shader_cache: its own
# write, not pmvs's (docs/reliability.md, "The suite's own writes"); here it goes into TMPDIR.
export MESA_SHADER_CACHE_DIR=$TMPDIR/mesa_shader_cache

list() { find /tmp "$home" -mindepth 1 -not -path "$TMPDIR" -not -path "$TMPDIR/*" | sort -u; }
before=$(list)
"$@"
rc=$?
rm -rf "$TMPDIR"
stray=$(comm -13 <(printf '%s\n' "$before") <(list) | sed '/^$/d')
if [ -n "$stray" ]; then
  echo "stray_writes.sh: written outside the test's TMPDIR:" >&2
  sed 's/^/  /' <<<"$stray" >&2
  [ "$rc" -eq 0 ] && rc=1
fi
exit "$rc"
