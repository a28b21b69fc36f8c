// The AVX-512 F/BW moment kernels (no VNNI: Skylake-SP and the like), kernels_avx512.inc compiled
// with -mavx512f -mavx512bw -mfma (CMakeLists.txt).
#define PMVS_KERNEL_SET kAvx512BwKernels
#define PMVS_KERNEL_NAME "avx512-bw"
#include "moments/kernels_avx512.inc"
