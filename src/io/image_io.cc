#include "io/image_io.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "core/error.h"
#include "io/atomic_file.h"

namespace pmvs {
namespace {

cv::Mat Decode(const std::string& path, int flags) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": image file not found");
  cv::Mat m;
  try {
    m = cv::imread(path, flags);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot decode image: " + e.msg);
  }
  if (m.empty()) {
    throw InputError(path + ": cannot decode image (unreadable, corrupt, or not PNG/PGM/JPEG)");
  }
  return m;
}

void Encode(const std::string& path, const cv::Mat& m) {
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(".png", m, bytes);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot encode PNG: " + e.msg);
  }
  if (!ok) throw InputError(path + ": cannot encode PNG");
  WriteFileAtomic(path,
                  std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace

GrayImage ReadGrayImage(const std::string& path) {
  cv::Mat m = Decode(path, cv::IMREAD_UNCHANGED);
  double scale = 1.0;
  if (m.depth() == CV_16U) {
    scale = 255.0 / 65535.0;
  } else if (m.depth() != CV_8U) {
    throw InputError(path + ": unsupported pixel depth (only 8- and 16-bit images)");
  }
  cv::Mat f;
  m.convertTo(f, CV_32F, scale);
  const int channels = f.channels();
  GrayImage out(f.rows, f.cols);
  for (int v = 0; v < f.rows; ++v) {
    const float* row = f.ptr<float>(v);
    for (int u = 0; u < f.cols; ++u) {
      const float* p = row + u * channels;
      // OpenCV stores colour as B, G, R (, A); gray + alpha as G, A.
      out(v, u) = channels >= 3 ? 0.114f * p[0] + 0.587f * p[1] + 0.299f * p[2] : p[0];
    }
  }
  return out;
}

RgbImage ReadTexturePng(const std::string& path) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": texture file not found");
  std::ifstream in(path, std::ios::binary);
  unsigned char head[8] = {};
  in.read(reinterpret_cast<char*>(head), 8);
  if (in.gcount() != 8 || std::memcmp(head, kSignature, 8) != 0) {
    throw InputError(path + ": texture is not a PNG file (bad signature)");
  }
  cv::Mat bgr = Decode(path, cv::IMREAD_COLOR);  // 8-bit, 3 channels, whatever the file holds
  RgbImage out;
  out.width = bgr.cols;
  out.height = bgr.rows;
  out.data.resize(3 * out.width * out.height);
  for (int v = 0; v < bgr.rows; ++v) {
    const unsigned char* row = bgr.ptr<unsigned char>(v);
    for (int u = 0; u < bgr.cols; ++u) {
      std::uint8_t* p = out.pixel(u, v);
      p[0] = row[3 * u + 2];
      p[1] = row[3 * u + 1];
      p[2] = row[3 * u + 0];
    }
  }
  return out;
}

void WritePng(const std::string& path, const GrayImage& image) {
  Gray8Image g = (image.cwiseMax(0.0f).cwiseMin(255.0f) + 0.5f).cast<std::uint8_t>();
  WritePng(path, g);
}

void WritePng(const std::string& path, const Gray8Image& image) {
  cv::Mat m(static_cast<int>(image.rows()), static_cast<int>(image.cols()), CV_8UC1,
            const_cast<std::uint8_t*>(image.data()));
  Encode(path, m);
}

void WritePng(const std::string& path, const RgbImage& image) {
  if (image.data.size() != 3 * image.width * image.height) {
    throw std::invalid_argument(path + ": RgbImage data size does not match width * height");
  }
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.data.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  Encode(path, bgr);
}

}  // namespace pmvs
