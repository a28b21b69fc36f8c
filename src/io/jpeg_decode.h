// JPEG through libjpeg (libjpeg-turbo's libjpeg.txt). libjpeg reports errors through
// error_exit, which here records the message and longjmps out of one C-style function with no
// C++ object live across its setjmp; the failure becomes an InputError naming the file.
#pragma once
#include <string>

#include "io/decoded_image.h"

namespace pmvs {

// True when `bytes` start with a JPEG's SOI marker and the first marker's 0xFF.
bool LooksLikeJpeg(const std::string& bytes);

// Decodes as OpenCV's imread(IMREAD_UNCHANGED) did (its JpegDecoder): one channel for a
// one-component (gray) file, else 8-bit R, G, B (CMYK converted with OpenCV's formula); libjpeg's
// default decompression parameters. `path` only names the file in errors.
DecodedImage DecodeJpeg(const std::string& path, const std::string& bytes);

// The libjpeg this program was built against, e.g. "libjpeg-turbo 2.1.5 (libjpeg API 62)".
std::string JpegLibraryVersion();

}  // namespace pmvs
