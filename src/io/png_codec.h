// PNG through libpng (http://www.libpng.org/pub/png/libpng-manual.txt). libpng reports errors by
// longjmp: each call below keeps that inside one C-style function with no C++ object live across
// its setjmp, and turns a failure into an InputError naming the file.
#pragma once
#include <cstdint>
#include <string>

#include "io/decoded_image.h"

namespace pmvs {

// How the pixels come back, the two ways OpenCV's imread read PNGs before (its PngDecoder):
enum class PngRead {
  // IMREAD_UNCHANGED: gray stays 1 channel, gray + alpha becomes 4 (G, G, G, A), RGB and palette
  // 3 (4 with a tRNS chunk), RGBA 4; 16-bit files stay 16-bit; 1/2/4-bit gray expands to 8 bits.
  kUnchanged,
  // IMREAD_COLOR: always 8-bit RGB; 16-bit samples keep their high byte, alpha is dropped.
  kRgb8,
};

// Decodes the PNG file held in `bytes`; `path` only names it in errors.
DecodedImage DecodePng(const std::string& path, const std::string& bytes, PngRead mode);

// Encodes 8-bit gray (channels 1) or RGB (channels 3) rows with OpenCV's imencode(".png")
// settings (SUB filter, zlib level 1, Z_RLE); `path` only names it in errors.
std::string EncodePng(const std::string& path, const std::uint8_t* pixels, int width, int height,
                      int channels);

// Encodes 16-bit gray rows (native std::uint16_t samples), with the same settings.
std::string EncodePng16(const std::string& path, const std::uint16_t* samples, int width,
                        int height);

// The libpng version this program runs with.
std::string PngLibraryVersion();

}  // namespace pmvs
