#include "core/plane_raster.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/error.h"
#include "core/plane_warp.h"

namespace pmvs {
namespace {

using raster_kernels::kBlock;
using raster_kernels::LevelRow;
using raster_kernels::PairLevel;
using raster_kernels::RasterRow;
using raster_kernels::RasterKernels;

std::uint32_t Fixed88(float x) {
  const float c = std::clamp(x, 0.0f, 65535.0f / 256.0f);
  return static_cast<std::uint32_t>(std::lround(c * 256.0f));
}

// The pair grid of one level (core/plane_raster_kernels.h, PairLevel).
std::vector<std::uint32_t> PairGrid(const GrayImage& level, float background) {
  const int cols = static_cast<int>(level.cols()), rows = static_cast<int>(level.rows());
  const int stride = cols + 1;
  const std::uint32_t bg = Fixed88(background);
  auto texel = [&](int u, int v) {
    return u < 0 || v < 0 || u >= cols || v >= rows ? bg : Fixed88(level(v, u));
  };
  std::vector<std::uint32_t> grid(static_cast<std::size_t>(stride) * (rows + 2));
  for (int gy = 0; gy < rows + 2; ++gy) {
    for (int gx = 0; gx < stride; ++gx) {
      grid[static_cast<std::size_t>(gy) * stride + gx] =
          texel(gx - 1, gy - 1) | (texel(gx, gy - 1) << 16);
    }
  }
  return grid;
}

// The next mipmap level: the 2 x 2 box average (glGenerateMipmap's filter for power-of-two
// sizes; an odd last row or column is dropped), at least 1 x 1.
GrayImage HalfLevel(const GrayImage& l) {
  const int cols = std::max<int>(1, l.cols() / 2), rows = std::max<int>(1, l.rows() / 2);
  GrayImage out(rows, cols);
  for (int v = 0; v < rows; ++v) {
    for (int u = 0; u < cols; ++u) {
      const int u0 = std::min<int>(2 * u, l.cols() - 1), u1 = std::min<int>(2 * u + 1, l.cols() - 1);
      const int v0 = std::min<int>(2 * v, l.rows() - 1), v1 = std::min<int>(2 * v + 1, l.rows() - 1);
      out(v, u) = 0.25f * ((l(v0, u0) + l(v0, u1)) + (l(v1, u0) + l(v1, u1)));
    }
  }
  return out;
}

const RasterKernels& KernelsFor(SimdPath path) {
  switch (path) {
#if defined(PMVS_X86_KERNELS)
    case SimdPath::kAvx2: return raster_kernels::kAvx2Raster;
    case SimdPath::kAvx512Bw:
    case SimdPath::kAvx512Vnni: return raster_kernels::kAvx512Raster;
#endif
    default: return raster_kernels::kScalarRaster;
  }
}

// The homography of eq. (R1), docs/robot_models.md: level-0 texel coordinates (tu, tv) of the
// point of the plane seen at pixel (u, v) are (hu . p) / (hw . p) with p = (u, v, 1), and
// hw . p = texel / Z > 0 exactly where the ray meets the plane in front of the camera.
struct Homography {
  Eigen::Vector3d hu, hv, hw;  // coefficients of (1, u, v)
};

Homography MakeHomography(const Eigen::Isometry3d& c_T_o, const Intrinsics& k, double texel,
                          int cols, int rows) {
  const Plane plane = PlaneFromPose(c_T_o);  // 1/Z = A x + B y + C
  const Eigen::Matrix3d Rt = c_T_o.linear().transpose();
  const Eigen::Vector3d Rtt = Rt * c_T_o.translation();
  const Eigen::Vector3d zi(plane.A, plane.B, plane.C);  // 1/Z = zi . (x, y, 1)
  // Target point P = Rt (d Z - t), d = (x, y, 1): tu = P.x / texel + cols / 2 - 1/2, so
  // tu (zi . d) texel = Rt.row(0) . d - (Rtt.x - (cols / 2 - 1/2) texel) (zi . d).
  const double cu = 0.5 * cols - 0.5, cv = 0.5 * rows - 0.5;
  const Eigen::Vector3d nu = Rt.row(0).transpose() - (Rtt.x() - cu * texel) * zi;
  const Eigen::Vector3d nv = Rt.row(1).transpose() - (Rtt.y() - cv * texel) * zi;
  const Eigen::Vector3d w = texel * zi;
  // In pixels: d = (x, y, 1) with x = (u - cx) / fx, y = (v - cy) / fy.
  auto in_pixels = [&](const Eigen::Vector3d& a) {
    return Eigen::Vector3d(a.z() - a.x() * k.cx / k.fx - a.y() * k.cy / k.fy, a.x() / k.fx,
                           a.y() / k.fy);
  };
  return {in_pixels(nu), in_pixels(nv), in_pixels(w)};
}

// The level of detail of eq. (R2) at pixel (u, v) for sub-samples 1/n pixel apart:
// lambda = log2(rho), rho the longer of the two texel-space steps of one sub-sample; 0 where the
// plane is magnified (rho <= 1) or not in view.
double LevelOfDetail(const Homography& H, double u, double v, int n) {
  const double w = H.hw.x() + H.hw.y() * u + H.hw.z() * v;
  if (!(w > 0)) return 0;
  const double tu = (H.hu.x() + H.hu.y() * u + H.hu.z() * v) / w;
  const double tv = (H.hv.x() + H.hv.y() * u + H.hv.z() * v) / w;
  const double du_u = H.hu.y() - tu * H.hw.y(), dv_u = H.hv.y() - tv * H.hw.y();
  const double du_v = H.hu.z() - tu * H.hw.z(), dv_v = H.hv.z() - tv * H.hw.z();
  const double rho2 = std::max(du_u * du_u + dv_u * dv_u, du_v * du_v + dv_v * dv_v) / (w * w * n * n);
  if (!(rho2 > 1) || !std::isfinite(rho2)) return 0;
  return 0.5 * std::log2(rho2);
}

}  // namespace

PlaneRaster::PlaneRaster(const GrayImage& texture, double texture_width_m, float background)
    : cols_(static_cast<int>(texture.cols())),
      rows_(static_cast<int>(texture.rows())),
      texel_(texture_width_m / texture.cols()),
      background_(background) {
  if (texture.size() == 0 || !(texture_width_m > 0)) {
    throw InputError("plane raster: empty texture or non-positive texture width");
  }
  GrayImage level = texture;
  for (;;) {
    grids_.push_back(PairGrid(level, background));
    PairLevel L;
    L.cols = static_cast<int>(level.cols());
    L.rows = static_cast<int>(level.rows());
    L.stride = L.cols + 1;
    L.scale_x = static_cast<double>(L.cols) / cols_;
    L.scale_y = static_cast<double>(L.rows) / rows_;
    L.offset_x = 0.5 * L.scale_x - 0.5;
    L.offset_y = 0.5 * L.scale_y - 0.5;
    levels_.push_back(L);
    if (level.cols() == 1 && level.rows() == 1) break;
    level = HalfLevel(level);
  }
  for (std::size_t l = 0; l < levels_.size(); ++l) levels_[l].pairs = grids_[l].data();
}

void PlaneRaster::RenderRows(const Eigen::Isometry3d& c_T_o, const Intrinsics& k,
                             const PlaneRasterOptions& opt, raster_kernels::RasterRowFn row_fn,
                             int v0, int v1, GrayImage* image) const {
  const int n = std::max(1, opt.supersample), width = opt.width;
  const Homography H = MakeHomography(c_T_o, k, texel_, cols_, rows_);
  const int max_level = opt.mipmaps ? levels() - 1 : 0;
  const int nblocks = (width + kBlock - 1) / kBlock;
  std::vector<std::int8_t> block_level(nblocks);
  std::vector<float> block_frac(nblocks), offsets(n);
  std::vector<LevelRow> level_rows(max_level + 1);
  for (int j = 0; j < n; ++j) offsets[j] = static_cast<float>(-0.5 + (j + 0.5) / n);
  RasterRow r;
  r.levels = levels_.data();
  r.width = width;
  r.n = n;
  r.offsets = offsets.data();
  r.hw = static_cast<float>(H.hw.y());
  r.level_rows = level_rows.data();
  r.block_level = block_level.data();
  r.block_frac = block_frac.data();
  r.background = 256.0f * background_;
  r.scale = 1.0f / static_cast<float>(256 * n * n);
  for (int v = v0; v < v1; ++v) {
    int lo = max_level, hi = 0;  // the levels this row's blocks sample
    for (int b = 0; b < nblocks; ++b) {
      const double uc = 0.5 * (b * kBlock + std::min(width, (b + 1) * kBlock) - 1);
      const double lambda = max_level > 0 ? LevelOfDetail(H, uc, v, n) : 0;
      int level = 0;
      double frac = 0;
      if (lambda > 0) {
        level = static_cast<int>(std::floor(lambda));
        frac = lambda - level;
        if (level >= max_level) level = max_level, frac = 0;
      }
      block_level[b] = static_cast<std::int8_t>(level);
      block_frac[b] = static_cast<float>(frac);
      lo = std::min(lo, level);
      hi = std::max(hi, block_frac[b] != 0.0f ? level + 1 : level);
    }
    r.acc = image->data() + static_cast<std::size_t>(v) * width;
    for (int i = 0; i < n; ++i) {
      const double vs = v - 0.5 + (i + 0.5) / n;
      // Along the sub-row: w = cw + hw s; level l's x w = (tu sx + ox) w = cu_l + hu_l s.
      const double cw = H.hw.x() + H.hw.z() * vs, cu = H.hu.x() + H.hu.z() * vs,
                   cv = H.hv.x() + H.hv.z() * vs;
      r.cw = static_cast<float>(cw);
      for (int l = lo; l <= hi; ++l) {
        const PairLevel& L = levels_[l];
        level_rows[l].cu = static_cast<float>(cu * L.scale_x + L.offset_x * cw);
        level_rows[l].hu = static_cast<float>(H.hu.y() * L.scale_x + L.offset_x * H.hw.y());
        level_rows[l].cv = static_cast<float>(cv * L.scale_y + L.offset_y * cw);
        level_rows[l].hv = static_cast<float>(H.hv.y() * L.scale_y + L.offset_y * H.hw.y());
      }
      r.first = i == 0;
      r.last = i == n - 1;
      row_fn(r);
    }
  }
}

void PlaneRaster::Render(const Eigen::Isometry3d& c_T_o, const Intrinsics& k,
                         const PlaneRasterOptions& opt, GrayImage* image,
                         DepthImage* depth) const {
  if (opt.width < 1 || opt.height < 1) throw InputError("plane raster: empty image size");
  const RasterKernels& kernels = KernelsFor(opt.simd ? *opt.simd : ActiveSimdPath());
  const raster_kernels::RasterRowFn row_fn = kernels.row;
  const int threads = std::clamp(opt.threads, 1, opt.height);
  if (image != nullptr) image->resize(opt.height, opt.width);
  if (image == nullptr) {
  } else if (threads == 1) {
    RenderRows(c_T_o, k, opt, row_fn, 0, opt.height, image);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
      const int v0 = opt.height * t / threads, v1 = opt.height * (t + 1) / threads;
      pool.emplace_back([&, v0, v1] { RenderRows(c_T_o, k, opt, row_fn, v0, v1, image); });
    }
    for (std::thread& t : pool) t.join();
  }
  if (depth == nullptr) return;
  // Z = 1 / (A x + B y + C) at the pixel centres (eq. 11), 0 where the ray misses the plane; in
  // single precision along each row (a relative error of about 1e-7).
  const Plane plane = PlaneFromPose(c_T_o);
  depth->resize(opt.height, opt.width);
  const float dzi = static_cast<float>(plane.A / k.fx);
  for (int v = 0; v < opt.height; ++v) {
    const float zi0 = static_cast<float>(plane.InverseDepth(k.x(0), k.y(v)));
    kernels.depth_row(zi0, dzi, opt.width, depth->data() + static_cast<std::size_t>(v) * opt.width);
  }
}

GrayImage PlaneRaster::Render(const Eigen::Isometry3d& c_T_o, const Intrinsics& k,
                              const PlaneRasterOptions& opt) const {
  GrayImage image;
  Render(c_T_o, k, opt, &image);
  return image;
}

}  // namespace pmvs
