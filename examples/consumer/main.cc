// Prints m00 of an image (eq. 1, with pmvs's convention: I / 255, dA = 1 / (fx fy); README,
// "pmvs moments") as its last line, "%.17g", so that a test can compare it with `pmvs moments`.
//   pmvs_consumer IMAGE [FX FY CX CY]      (default intrinsics: fx = fy = 1, cx = cy = 0)
#include <pmvs/core/error.h>
#include <pmvs/io/image_io.h>
#include <pmvs/moments/moments.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2 && argc != 6) {
    std::fprintf(stderr, "usage: %s IMAGE [FX FY CX CY]\n", argv[0]);
    return 2;
  }
  pmvs::Intrinsics k{1, 1, 0, 0};
  if (argc == 6) {
    k = {std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5])};
  }
  try {
    pmvs::ValidateIntrinsics(k);
    const pmvs::GrayImage image = pmvs::ReadGrayImage(argv[1]);
    pmvs::MomentOptions opt;
    opt.order =
        4;  // what `pmvs moments` computes (its features need order 4): same sums, same bits
    const pmvs::Moments m = pmvs::ComputeMoments(image, k, opt);
    std::printf("%s: %dx%d, fx %g fy %g\n", argv[1], static_cast<int>(image.cols()),
                static_cast<int>(image.rows()), k.fx, k.fy);
    std::printf("%.17g\n", m(0, 0));
  } catch (const pmvs::InputError& e) {
    std::fprintf(stderr, "pmvs_consumer: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
