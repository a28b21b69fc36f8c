// The plane raster's row loop for any CPU (core/plane_raster_kernels.h).
#include "core/plane_raster_kernels.h"

namespace pmvs::raster_kernels {
namespace {

void ScalarRow(const RasterRow& r) { RowScalar(r, 0, r.width); }
void ScalarDepthRow(float zi0, float dzi, int width, float* depth) {
  DepthScalar(zi0, dzi, 0, width, depth);
}

}  // namespace

const RasterKernels kScalarRaster = {ScalarRow, ScalarDepthRow};

}  // namespace pmvs::raster_kernels
