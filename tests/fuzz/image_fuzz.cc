// libFuzzer harness for the image loaders (scripts/fuzz, docs/reliability.md): the bytes are
// written to a temporary file and read with ReadGrayImage (PNG, JPEG or Netpbm) and
// ReadTexturePng (PNG only). Each must return an image or throw pmvs::InputError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "io/image_io.h"

namespace {

const std::string& TempPath() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/pmvs_image_fuzz_" + std::to_string(getpid());
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The decoders refuse images above 2^30 pixels (io/decoded_image.h), but a 10^8-pixel header
  // would still take seconds to allocate: keep the inputs (and so the decoded sizes) small.
  if (size > 64 * 1024) return 0;
  const std::string& path = TempPath();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const pmvs::GrayImage g = pmvs::ReadGrayImage(path);
    if (g.size() > 0) (void)g.sum();
  } catch (const pmvs::InputError&) {
  }
  try {
    const pmvs::RgbImage t = pmvs::ReadTexturePng(path);
    if (t.data.size() != 3u * t.width * t.height) __builtin_trap();
  } catch (const pmvs::InputError&) {
  }
  return 0;
}
