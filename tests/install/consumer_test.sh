#!/usr/bin/env bash
# ctest install.consumer: `cmake --install` into a temporary prefix, then examples/consumer built
# against it with find_package(pmvs) must print the m00 that the installed `pmvs moments` prints
# for the same image (to the last bit), and the closed-form m00 of an image made here.
#   tests/install/consumer_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 build=$2
tmp=$(mktemp -d /tmp/pmvs_consumer_test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log"
# A consumer build knows nothing of this tree: no cache, no ccache, only the prefix.
cmake -S "$src/examples/consumer" -B "$tmp/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" >"$tmp/configure.log" || { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/consumer" >"$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
consumer=$tmp/consumer/pmvs_consumer pmvs=$tmp/prefix/bin/pmvs

# m00 of pmvs moments' JSON, printed the way the consumer prints it (%.17g of the same double).
pmvs_m00() {
  "$pmvs" moments "$1" --fx "$2" --fy "$3" --cx "$4" --cy "$5" |
    /usr/bin/python3 -c 'import json, sys; print("%.17g" % json.load(sys.stdin)["moments"]["00"])'
}
check() {  # image fx fy cx cy [expected]
  local got want
  got=$("$consumer" "$@" | tail -n 1)
  want=$(pmvs_m00 "$@")
  echo "$1 (fx $2): consumer m00 $got, pmvs moments $want"
  [ "$got" = "$want" ] || { echo "install.consumer: m00 differs" >&2; exit 1; }
}
check "$src/textures/graffiti.png" 300 300 255.5 255.5
check "$src/textures/natural.png" 512 400 100 120

# An 8x6 PGM with a 3x2 block of 255 and one pixel of 51: m00 = (6 + 0.2) / (fx fy), exactly.
printf 'P5\n8 6\n255\n' >"$tmp/block.pgm"
/usr/bin/python3 -c '
import sys
img = bytearray(48)
for v in (1, 2):
    for u in (2, 3, 4):
        img[v * 8 + u] = 255
img[5 * 8 + 7] = 51
sys.stdout.buffer.write(img)' >>"$tmp/block.pgm"
got=$("$consumer" "$tmp/block.pgm" 2 5 0 0 | tail -n 1)
want=$(/usr/bin/python3 -c 'print("%.17g" % ((6 + 51 / 255) / 10))')
echo "block.pgm (fx 2, fy 5): consumer m00 $got, closed form $want"
/usr/bin/python3 -c "import sys; g, w = float('$got'), float('$want'); sys.exit(abs(g - w) > 1e-15 * w)" ||
  { echo "install.consumer: m00 of block.pgm is not the closed form" >&2; exit 1; }
check "$tmp/block.pgm" 2 5 0 0
echo "install.consumer: ok"
