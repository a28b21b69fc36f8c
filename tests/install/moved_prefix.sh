# Sourced by the install tests that need a relocated install: with src and build set to the
# source and build trees, installs build into a temporary prefix, moves the prefix (so nothing
# may depend on where it was installed), and sets tmp (removed at exit) and prefix (the moved one).
#   . tests/install/moved_prefix.sh NAME     (NAME labels the temporary folder)
tmp=$(mktemp -d "/tmp/pmvs_$1.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/first" >"$tmp/install.log"
mv "$tmp/first" "$tmp/moved"
prefix=$tmp/moved
