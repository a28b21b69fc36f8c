// Reading and writing images. Errors name the file: InputError for anything missing, unreadable
// or corrupt, so a bad texture or reference image fails before a run starts.
#pragma once
#include <string>

#include "core/image.h"

namespace pmvs {

// PNG (libpng), JPEG (libjpeg) or Netpbm P1..P6 (io/pnm_decode.h), told apart by their first
// bytes, as gray values 0..255, the pixels OpenCV's imread(IMREAD_UNCHANGED) gave before:
// - colour is converted with ITU-R BT.601 luma, Y = 0.299 R + 0.587 G + 0.114 B, in float (no
//   rounding to 8 bits); an alpha channel is ignored (gray + alpha goes through the formula too);
// - 16-bit images are scaled by 255 / 65535, so they land on the same 0..255 scale.
GrayImage ReadGrayImage(const std::string& path);

// A texture for the target: must be a PNG (checked by its 8 signature bytes, since MuJoCo
// reads textures by that format), decoded as 8-bit RGB. Gray PNGs come back with R = G = B.
RgbImage ReadTexturePng(const std::string& path);

// 8-bit PNG, written atomically. Gray values are rounded and clamped to 0..255.
void WritePng(const std::string& path, const GrayImage& image);
void WritePng(const std::string& path, const Gray8Image& image);
void WritePng(const std::string& path, const RgbImage& image);
// A depth image (metres) as 16-bit gray PNG in millimetres, rounded to the nearest; 0 where
// nothing is seen, 65535 for 65.535 m and beyond (docs/outputs.md, depth frames).
void WriteDepthPng(const std::string& path, const DepthImage& depth);

}  // namespace pmvs
