// The AVX-512 F/BW/VNNI moment kernels (Ice Lake, Zen 4 and later), kernels_avx512.inc compiled
// with -mavx512f -mavx512bw -mavx512vnni -mfma (CMakeLists.txt).
#define PMVS_KERNEL_SET kAvx512VnniKernels
#define PMVS_KERNEL_NAME "avx512-vnni"
#include "moments/kernels_avx512.inc"
