#include "io/png_codec.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

#include "core/error.h"

namespace pmvs {
namespace {

// Everything the C-style functions touch: plain data, so a longjmp out of libpng skips no
// destructor.
struct PngIo {
  const unsigned char* in = nullptr;  // reading: the file's bytes
  std::size_t in_size = 0;
  std::size_t in_pos = 0;
  std::string* out = nullptr;  // writing: appended to (owned by the caller)
  char message[256] = {};      // the first error libpng reported
};

void OnError(png_structp png, png_const_charp msg) {
  auto* io = static_cast<PngIo*>(png_get_error_ptr(png));
  if (io->message[0] == '\0') std::snprintf(io->message, sizeof io->message, "%s", msg);
  png_longjmp(png, 1);
}

// Warnings (an ancillary chunk with a bad CRC, a known-incorrect sRGB profile) change no pixel.
void OnWarning(png_structp, png_const_charp) {}

void ReadBytes(png_structp png, png_bytep out, png_size_t n) {
  auto* io = static_cast<PngIo*>(png_get_io_ptr(png));
  if (n > io->in_size - io->in_pos) png_error(png, "file ends before the image does");
  std::memcpy(out, io->in + io->in_pos, n);
  io->in_pos += n;
}

void WriteBytes(png_structp png, png_bytep data, png_size_t n) {
  auto* io = static_cast<PngIo*>(png_get_io_ptr(png));
  bool ok = true;
  try {
    io->out->append(reinterpret_cast<const char*>(data), n);
  } catch (const std::bad_alloc&) {
    ok = false;
  }
  if (!ok) png_error(png, "out of memory");
}

void Flush(png_structp) {}

constexpr bool kLittleEndian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

// The result of DecodeRaw: `pixels` is malloc'd, `height` rows of `rowbytes`.
struct RawPng {
  int width = 0, height = 0, channels = 0, depth = 8;
  unsigned char* pixels = nullptr;
};

// C-style: returns false with io->message set on any error; no C++ object lives across setjmp.
// The transformations are PngDecoder::readData's in OpenCV 4.6, in its order.
bool DecodeRaw(PngIo* io, bool rgb8, RawPng* out) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, io, OnError, OnWarning);
  if (png == nullptr) {
    std::snprintf(io->message, sizeof io->message, "cannot create a libpng reader");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::snprintf(io->message, sizeof io->message, "cannot create a libpng reader");
    return false;
  }
  unsigned char* volatile pixels = nullptr;
  png_bytep* volatile rows = nullptr;
  if (setjmp(png_jmpbuf(png))) {
    std::free(pixels);
    std::free(rows);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, io, ReadBytes);
  png_read_info(png, info);
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
  png_get_IHDR(png, info, &width, &height, &bit_depth, &color_type, nullptr, nullptr, nullptr);
  if (!ImageSizeOk(static_cast<long>(width), static_cast<long>(height)))
    png_error(png, "image size out of range");

  int channels = 1;
  int depth = 8;
  if (rgb8) {
    channels = 3;
  } else {
    switch (color_type) {
      case PNG_COLOR_TYPE_RGB:
      case PNG_COLOR_TYPE_PALETTE: {
        png_bytep trans = nullptr;
        int num_trans = 0;
        png_color_16p trans_values = nullptr;
        png_get_tRNS(png, info, &trans, &num_trans, &trans_values);
        channels = num_trans > 0 ? 4 : 3;
        break;
      }
      case PNG_COLOR_TYPE_GRAY_ALPHA:
      case PNG_COLOR_TYPE_RGB_ALPHA:
        channels = 4;
        break;
      default:
        channels = 1;
    }
    if (bit_depth == 16) depth = 16;
  }
  const bool color = channels > 1;
  if (depth == 8 && bit_depth == 16)
    png_set_strip_16(png);
  else if (kLittleEndian)
    png_set_swap(png);
  if (channels < 4)
    png_set_strip_alpha(png);
  else
    png_set_tRNS_to_alpha(png);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((color_type & PNG_COLOR_MASK_COLOR) == 0 && bit_depth < 8)
    png_set_expand_gray_1_2_4_to_8(png);
  // OpenCV asked for B, G, R here (png_set_bgr); R, G, B is the same samples in another order.
  if ((color_type & PNG_COLOR_MASK_COLOR) && color) {
  } else if (color) {
    png_set_gray_to_rgb(png);
  } else {
    png_set_rgb_to_gray(png, 1, 0.299, 0.587);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);

  const std::size_t rowbytes = png_get_rowbytes(png, info);
  if (rowbytes != static_cast<std::size_t>(width) * channels * (depth / 8))
    png_error(png, "unexpected row size after the transformations");
  pixels = static_cast<unsigned char*>(std::malloc(rowbytes * height));
  rows = static_cast<png_bytep*>(std::malloc(sizeof(png_bytep) * height));
  if (pixels == nullptr || rows == nullptr) png_error(png, "out of memory");
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = pixels + y * rowbytes;
  png_read_image(png, rows);
  png_read_end(png, info);

  std::free(rows);
  png_destroy_read_struct(&png, &info, nullptr);
  out->width = static_cast<int>(width);
  out->height = static_cast<int>(height);
  out->channels = channels;
  out->depth = depth;
  out->pixels = pixels;
  return true;
}

// C-style, as DecodeRaw; appends the file to *io->out.
// bits 8 or 16; 16-bit samples are native std::uint16_t, written big-endian as PNG stores them.
bool EncodeRaw(PngIo* io, const std::uint8_t* pixels, int width, int height, int channels,
               int bits) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, io, OnError, OnWarning);
  if (png == nullptr) {
    std::snprintf(io->message, sizeof io->message, "cannot create a libpng writer");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(io->message, sizeof io->message, "cannot create a libpng writer");
    return false;
  }
  png_bytep* volatile rows = nullptr;
  if (setjmp(png_jmpbuf(png))) {
    std::free(rows);
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, io, WriteBytes, Flush);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_compression_strategy(png, Z_RLE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bits,
               channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::uint16_t one = 1;
  if (bits == 16 && *reinterpret_cast<const std::uint8_t*>(&one) == 1) png_set_swap(png);
  rows = static_cast<png_bytep*>(std::malloc(sizeof(png_bytep) * (height > 0 ? height : 1)));
  if (rows == nullptr) png_error(png, "out of memory");
  const std::size_t stride = static_cast<std::size_t>(width) * channels * (bits / 8);
  for (int y = 0; y < height; ++y) rows[y] = const_cast<png_bytep>(pixels + y * stride);
  png_write_image(png, rows);
  png_write_end(png, info);
  std::free(rows);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

DecodedImage DecodePng(const std::string& path, const std::string& bytes, PngRead mode) {
  PngIo io;
  io.in = reinterpret_cast<const unsigned char*>(bytes.data());
  io.in_size = bytes.size();
  RawPng raw;
  if (!DecodeRaw(&io, mode == PngRead::kRgb8, &raw)) {
    throw InputError(path + ": cannot decode image (unreadable, corrupt, or not PNG/PGM/JPEG): " +
                     "PNG: " + io.message);
  }
  DecodedImage out;
  out.width = raw.width;
  out.height = raw.height;
  out.channels = raw.channels;
  out.depth = raw.depth;
  const std::size_t n =
      static_cast<std::size_t>(raw.width) * raw.height * raw.channels * (raw.depth / 8);
  try {
    out.bytes.assign(raw.pixels, raw.pixels + n);
  } catch (...) {
    std::free(raw.pixels);
    throw;
  }
  std::free(raw.pixels);
  return out;
}

std::string EncodePng(const std::string& path, const std::uint8_t* pixels, int width, int height,
                      int channels) {
  if (width <= 0 || height <= 0 || (channels != 1 && channels != 3))
    throw InputError(path + ": cannot encode PNG: empty image");
  std::string out;
  PngIo io;
  io.out = &out;
  if (!EncodeRaw(&io, pixels, width, height, channels, 8))
    throw InputError(path + ": cannot encode PNG: " + io.message);
  return out;
}

std::string EncodePng16(const std::string& path, const std::uint16_t* samples, int width,
                        int height) {
  if (width <= 0 || height <= 0) throw InputError(path + ": cannot encode PNG: empty image");
  std::string out;
  PngIo io;
  io.out = &out;
  if (!EncodeRaw(&io, reinterpret_cast<const std::uint8_t*>(samples), width, height, 1, 16))
    throw InputError(path + ": cannot encode PNG: " + io.message);
  return out;
}

std::string PngLibraryVersion() { return png_get_libpng_ver(nullptr); }

}  // namespace pmvs
