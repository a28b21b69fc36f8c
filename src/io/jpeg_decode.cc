#include "io/jpeg_decode.h"

// jpeglib.h needs size_t and FILE declared first.
#include <cstddef>
#include <cstdio>
// clang-format off
#include <jpeglib.h>
// clang-format on

#include <csetjmp>
#include <cstdlib>
#include <cstring>

#include "core/error.h"

namespace pmvs {
namespace {

struct JpegError {
  jpeg_error_mgr pub;  // first, so that a j_common_ptr's err points here
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void OnError(j_common_ptr cinfo) {
  auto* err = reinterpret_cast<JpegError*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, err->message);
  std::longjmp(err->jump, 1);
}

// Warnings (a file cut short is decoded with its missing rows filled, as before) change nothing
// in the result; they are not printed.
void OnMessage(j_common_ptr) {}

struct RawJpeg {
  int width = 0, height = 0, channels = 0;
  unsigned char* pixels = nullptr;  // malloc'd
};

// C-style: false with err->message set on any error; no C++ object lives across setjmp.
bool DecodeRaw(const unsigned char* data, std::size_t size, JpegError* err, RawJpeg* out) {
  jpeg_decompress_struct cinfo;
  cinfo.err = jpeg_std_error(&err->pub);
  err->pub.error_exit = OnError;
  err->pub.output_message = OnMessage;
  err->message[0] = '\0';
  unsigned char* volatile pixels = nullptr;
  unsigned char* volatile row = nullptr;
  volatile bool complete = false;
  if (setjmp(err->jump)) {
    jpeg_destroy_decompress(&cinfo);
    std::free(row);
    if (!complete) {
      std::free(pixels);
      return false;
    }
    // Every row was decoded; only jpeg_finish_decompress failed after them.
    out->pixels = pixels;
    return true;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(&cinfo, TRUE);
  const bool color = cinfo.num_components > 1;
  if (color) {
    if (cinfo.num_components != 4) {
      cinfo.out_color_space = JCS_RGB;
      cinfo.out_color_components = 3;
    } else {
      cinfo.out_color_space = JCS_CMYK;
      cinfo.out_color_components = 4;
    }
  } else {
    cinfo.out_color_space = JCS_GRAYSCALE;
    cinfo.out_color_components = 1;
  }
  if (!ImageSizeOk(static_cast<long>(cinfo.image_width), static_cast<long>(cinfo.image_height))) {
    std::snprintf(err->message, sizeof err->message, "image size out of range");
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_start_decompress(&cinfo);
  const int width = static_cast<int>(cinfo.output_width);
  const int height = static_cast<int>(cinfo.output_height);
  const int channels = color ? 3 : 1;
  const int in_channels = cinfo.output_components;
  pixels = static_cast<unsigned char*>(
      std::malloc(static_cast<std::size_t>(width) * height * channels));
  row = static_cast<unsigned char*>(std::malloc(static_cast<std::size_t>(width) * in_channels));
  if (pixels == nullptr || row == nullptr) {
    std::snprintf(err->message, sizeof err->message, "out of memory");
    std::free(pixels);
    std::free(row);
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  out->width = width;
  out->height = height;
  out->channels = channels;
  for (int y = 0; y < height; ++y) {
    JSAMPROW rows[1] = {row};
    jpeg_read_scanlines(&cinfo, rows, 1);
    unsigned char* dst = pixels + static_cast<std::size_t>(y) * width * channels;
    if (in_channels == 4) {
      // CMYK to RGB as OpenCV's icvCvt_CMYK2BGR_8u_C4C3R.
      for (int x = 0; x < width; ++x) {
        const unsigned char* s = row + 4 * x;
        const int c = s[0], m = s[1], ye = s[2], k = s[3];
        dst[3 * x + 0] = static_cast<unsigned char>(k - ((255 - c) * k >> 8));
        dst[3 * x + 1] = static_cast<unsigned char>(k - ((255 - m) * k >> 8));
        dst[3 * x + 2] = static_cast<unsigned char>(k - ((255 - ye) * k >> 8));
      }
    } else {
      std::memcpy(dst, row, static_cast<std::size_t>(width) * channels);
    }
  }
  complete = true;
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  std::free(row);
  out->pixels = pixels;
  return true;
}

}  // namespace

bool LooksLikeJpeg(const std::string& bytes) {
  return bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xFF &&
         static_cast<unsigned char>(bytes[1]) == 0xD8 && static_cast<unsigned char>(bytes[2]) == 0xFF;
}

DecodedImage DecodeJpeg(const std::string& path, const std::string& bytes) {
  JpegError err;
  RawJpeg raw;
  if (!DecodeRaw(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), &err, &raw)) {
    throw InputError(path + ": cannot decode image (unreadable, corrupt, or not PNG/PGM/JPEG): " +
                     "JPEG: " + err.message);
  }
  DecodedImage out;
  out.width = raw.width;
  out.height = raw.height;
  out.channels = raw.channels;
  out.depth = 8;
  const std::size_t n = static_cast<std::size_t>(raw.width) * raw.height * raw.channels;
  try {
    out.bytes.assign(raw.pixels, raw.pixels + n);
  } catch (...) {
    std::free(raw.pixels);
    throw;
  }
  std::free(raw.pixels);
  return out;
}

#define PMVS_STR2(x) #x
#define PMVS_STR(x) PMVS_STR2(x)
std::string JpegLibraryVersion() {
#ifdef LIBJPEG_TURBO_VERSION
  return std::string("libjpeg-turbo ") + PMVS_STR(LIBJPEG_TURBO_VERSION) + " (libjpeg API " +
         std::to_string(JPEG_LIB_VERSION) + ")";
#else
  return "libjpeg API " + std::to_string(JPEG_LIB_VERSION);
#endif
}

}  // namespace pmvs
