#include "io/image_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/decoded_image.h"
#include "io/jpeg_decode.h"
#include "io/png_codec.h"
#include "io/pnm_decode.h"

namespace pmvs {
namespace {

const char kPngSignature[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};

bool LooksLikePng(const std::string& bytes) {
  return bytes.size() >= 8 && bytes.compare(0, 8, kPngSignature, 8) == 0;
}

std::string CannotDecode(const std::string& path) {
  return path + ": cannot decode image (unreadable, corrupt, or not PNG/PGM/JPEG)";
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(CannotDecode(path));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(CannotDecode(path));
  return bytes;
}

// The file's format is told by its first bytes, not by its name.
DecodedImage DecodeAny(const std::string& path, const std::string& bytes) {
  if (LooksLikeJpeg(bytes)) return DecodeJpeg(path, bytes);
  if (LooksLikePnm(bytes)) return DecodePnm(path, bytes);
  if (LooksLikePng(bytes)) return DecodePng(path, bytes, PngRead::kUnchanged);
  throw InputError(CannotDecode(path));
}

void Encode(const std::string& path, const std::uint8_t* pixels, int width, int height,
            int channels) {
  WriteFileAtomic(path, EncodePng(path, pixels, width, height, channels));
}

}  // namespace

GrayImage ReadGrayImage(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": image file not found");
  const DecodedImage m = DecodeAny(path, ReadAll(path));
  // 16-bit samples scale as OpenCV's convertTo(CV_32F, 255 / 65535) did: in float, by the scale
  // rounded to float.
  const float scale = m.depth == 16 ? static_cast<float>(255.0 / 65535.0) : 1.0f;
  const int channels = m.channels;
  GrayImage out(m.height, m.width);
  std::vector<float> row(static_cast<std::size_t>(m.width) * channels);
  for (int v = 0; v < m.height; ++v) {
    for (int u = 0; u < m.width; ++u)
      for (int c = 0; c < channels; ++c)
        row[u * channels + c] = m.depth == 16 ? static_cast<float>(m.Sample(u, v, c)) * scale
                                              : static_cast<float>(m.Sample(u, v, c));
    for (int u = 0; u < m.width; ++u) {
      const float* p = row.data() + u * channels;
      // R, G, B (, A); gray + alpha arrives as G, G, G, A.
      out(v, u) = channels >= 3 ? 0.114f * p[2] + 0.587f * p[1] + 0.299f * p[0] : p[0];
    }
  }
  return out;
}

RgbImage ReadTexturePng(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": texture file not found");
  const std::string bytes = ReadAll(path);
  if (!LooksLikePng(bytes)) {
    throw InputError(path + ": texture is not a PNG file (bad signature)");
  }
  const DecodedImage m = DecodePng(path, bytes, PngRead::kRgb8);  // 8-bit R, G, B
  RgbImage out;
  out.width = m.width;
  out.height = m.height;
  out.data.resize(3 * out.width * out.height);
  std::copy(m.bytes.begin(), m.bytes.end(), out.data.data());
  return out;
}

void WritePng(const std::string& path, const GrayImage& image) {
  Gray8Image g = (image.cwiseMax(0.0f).cwiseMin(255.0f) + 0.5f).cast<std::uint8_t>();
  WritePng(path, g);
}

void WritePng(const std::string& path, const Gray8Image& image) {
  Encode(path, image.data(), static_cast<int>(image.cols()), static_cast<int>(image.rows()), 1);
}

void WriteDepthPng(const std::string& path, const DepthImage& depth) {
  std::vector<std::uint16_t> mm(static_cast<std::size_t>(depth.size()));
  for (Eigen::Index i = 0; i < depth.size(); ++i) {
    const double z = depth.data()[i];
    mm[i] = z > 0 ? static_cast<std::uint16_t>(std::min(65535.0, std::round(z * 1000))) : 0;
  }
  WriteFileAtomic(path, EncodePng16(path, mm.data(), static_cast<int>(depth.cols()),
                                    static_cast<int>(depth.rows())));
}

void WritePng(const std::string& path, const RgbImage& image) {
  if (image.data.size() != 3 * image.width * image.height) {
    throw std::invalid_argument(path + ": RgbImage data size does not match width * height");
  }
  Encode(path, image.data.data(), image.width, image.height, 3);
}

}  // namespace pmvs
