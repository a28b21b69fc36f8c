#!/usr/bin/env bash
# The objects built with AVX flags (src/moments/kernels_avx*.cc, src/features/kernels_avx2_dense.cc,
# src/core/plane_raster_avx*.cc)
# define no global or weak symbol but their kernel table: an inline function or template instantiated there (a weak symbol) could
# otherwise be the copy the linker keeps for baseline code, which then dies with SIGILL on a CPU
# without AVX (src/moments/moment_kernels.h). Usage: kernel_symbols_test.sh libpmvs_math.a
set -euo pipefail
lib="$1"
syms=$(nm -A --defined-only "$lib" 2>/dev/null | grep -E '(^|:)(kernels|plane_raster)_avx[^:]*\.o:' || true)
if [ -z "$syms" ]; then
  echo "no AVX kernel objects in $lib (not an x86-64 build): nothing to check"
  exit 77
fi
# Fields: archive:member:address, type, name. Local (lower-case t, d, r, b) is fine. Under
# AddressSanitizer (-DPMVS_SANITIZE=ON) each instrumented global G also gets its one-byte ODR
# indicator __odr_asan.G (type B) with G's linkage: allowed for the kernel tables only, as they are.
table='_ZN4pmvs((14moment|13dense)_kernels.*KernelsE|14raster_kernels.*RasterE)'
bad=$(echo "$syms" | awk -v t="^$table\$" -v odr="^__odr_asan[.]$table\$" \
  '$2 !~ /^[tdrb]$/ && !($2 ~ /^[DR]$/ && $3 ~ t) && !($2 == "B" && $3 ~ odr)')
if [ -n "$bad" ]; then
  echo "AVX kernel objects export symbols other than their kernel table:"
  echo "$bad"
  exit 1
fi
echo "$(echo "$syms" | awk '$2 ~ /^[DR]$/' | wc -l) kernel tables exported, no other global or weak symbol"
