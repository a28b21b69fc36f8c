#include "io/pnm_decode.h"

#include <cctype>
#include <climits>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/error.h"

namespace pmvs {
namespace {

class Reader {
 public:
  Reader(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}

  [[noreturn]] void Fail(const std::string& why) const {
    throw InputError(path_ + ": cannot decode image (unreadable, corrupt, or not PNG/PGM/JPEG): " +
                     "PNM: " + why);
  }

  int Byte() {
    if (pos_ >= bytes_.size()) Fail("file ends before the image does");
    return static_cast<unsigned char>(bytes_[pos_++]);
  }

  void Bytes(std::uint8_t* out, std::size_t n) {
    if (n > bytes_.size() - pos_) Fail("file ends before the image does");
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
  }

  // A decimal number after white space and '#' comments; consumes the character after it, as
  // OpenCV's ReadNumber does (with maxdigits, stops after that many digits instead).
  int Number(int maxdigits = 0) {
    int code = Byte();
    while (!std::isdigit(code)) {
      if (code == '#') {
        do code = Byte();
        while (code != '\n' && code != '\r');
        code = Byte();
      } else if (std::isspace(code)) {
        while (std::isspace(code)) code = Byte();
      } else {
        Fail("unexpected character " + std::to_string(code) + " where a number was expected");
      }
    }
    long long val = 0;
    int digits = 0;
    do {
      val = val * 10 + (code - '0');
      if (val > INT_MAX) Fail("number too large");
      ++digits;
      if (maxdigits != 0 && digits >= maxdigits) break;
      code = Byte();
    } while (std::isdigit(code));
    return static_cast<int>(val);
  }

 private:
  const std::string& path_;
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

}  // namespace

bool LooksLikePnm(const std::string& bytes) {
  return bytes.size() >= 3 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '6' &&
         std::isspace(static_cast<unsigned char>(bytes[2]));
}

DecodedImage DecodePnm(const std::string& path, const std::string& bytes) {
  Reader r(path, bytes);
  if (r.Byte() != 'P') r.Fail("bad header");
  const int kind = r.Byte();
  int bpp = 0;  // 1 (bitmap), 8 (gray), 24 (colour)
  switch (kind) {
    case '1': case '4': bpp = 1; break;
    case '2': case '5': bpp = 8; break;
    case '3': case '6': bpp = 24; break;
    default: r.Fail("bad header");
  }
  const bool binary = kind >= '4';
  const int width = r.Number();
  const int height = r.Number();
  const int maxval = bpp == 1 ? 1 : r.Number();
  if (maxval > 65535) r.Fail("bad header (maxval above 65535)");
  if (width <= 0 || height <= 0 || maxval <= 0) r.Fail("bad header (zero size or maxval)");
  if (!ImageSizeOk(width, height)) r.Fail("image size out of range");

  DecodedImage out;
  out.width = width;
  out.height = height;
  out.channels = bpp == 24 ? 3 : 1;
  out.depth = maxval > 255 ? 16 : 8;
  const std::size_t row_samples = static_cast<std::size_t>(width) * out.channels;
  out.bytes.resize(row_samples * height * (out.depth / 8));

  // Plain files: value i becomes i * 255 / maxval (8-bit), a bitmap's 1 becomes 0 and 0 255.
  std::uint8_t palette[256] = {};
  if (out.depth == 8) {
    for (int i = 0; i <= maxval; ++i)
      palette[i] = static_cast<std::uint8_t>((i * 255 / maxval) ^ (bpp == 1 ? 255 : 0));
  }

  if (bpp == 1) {
    std::vector<std::uint8_t> src((width + 7) / 8);
    for (int y = 0; y < height; ++y) {
      std::uint8_t* dst = out.bytes.data() + static_cast<std::size_t>(y) * width;
      if (!binary) {
        for (int x = 0; x < width; ++x) dst[x] = palette[r.Number(1) != 0 ? 1 : 0];
      } else {
        r.Bytes(src.data(), src.size());
        for (int x = 0; x < width; ++x) dst[x] = palette[(src[x >> 3] >> (7 - (x & 7))) & 1];
      }
    }
    return out;
  }

  for (int y = 0; y < height; ++y) {
    std::uint8_t* dst = out.bytes.data() + static_cast<std::size_t>(y) * row_samples * (out.depth / 8);
    if (!binary) {
      for (std::size_t x = 0; x < row_samples; ++x) {
        int code = r.Number();
        if (static_cast<unsigned>(code) > static_cast<unsigned>(maxval)) code = maxval;
        if (out.depth == 8) {
          dst[x] = palette[code];
        } else {
          const std::uint16_t s = static_cast<std::uint16_t>(code);
          std::memcpy(dst + 2 * x, &s, 2);
        }
      }
    } else if (out.depth == 8) {
      r.Bytes(dst, row_samples);
    } else {
      std::vector<std::uint8_t> be(2 * row_samples);
      r.Bytes(be.data(), be.size());
      for (std::size_t x = 0; x < row_samples; ++x) {
        const std::uint16_t s = static_cast<std::uint16_t>((be[2 * x] << 8) | be[2 * x + 1]);
        std::memcpy(dst + 2 * x, &s, 2);
      }
    }
  }
  return out;
}

}  // namespace pmvs
