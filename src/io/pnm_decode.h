// Netpbm images (https://netpbm.sourceforge.net/doc/pbm.html, pgm.html, ppm.html), parsed by hand
// exactly as OpenCV's imread(IMREAD_UNCHANGED) read them before (its PxMDecoder), quirks included:
// - P5/P6 (binary) samples are taken as stored, P2/P3 (plain) ones are clamped to maxval and,
//   when maxval < 256, scaled by 255 / maxval in integers;
// - maxval > 255 gives 16-bit samples, not rescaled;
// - P1/P4 bitmaps give 0 for a set bit (black) and 255 for a clear one.
#pragma once
#include <string>

#include "io/decoded_image.h"

namespace pmvs {

// True when `bytes` start with 'P', a digit 1..6 and a white-space character.
bool LooksLikePnm(const std::string& bytes);

// 1 channel (P1, P2, P4, P5) or 3 (R, G, B: P3, P6). `path` only names the file in errors.
DecodedImage DecodePnm(const std::string& path, const std::string& bytes);

}  // namespace pmvs
