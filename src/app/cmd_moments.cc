// pmvs moments IMAGE: the photometric moments, features and interaction matrix of one image,
// printed as one JSON object (README, "pmvs moments").
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/command.h"
#include "core/error.h"
#include "features/feature.h"
#include "io/image_io.h"
#include "moments/moments.h"

namespace pmvs::app {
namespace {

struct MomentsArgs {
  std::string image, desired;
  double fx = 0, fy = 0, cx = 0, cy = 0, zstar = 1;
  int order = 3;
  std::vector<double> plane;
};

std::string Key(int p, int q) { return std::to_string(p) + std::to_string(q); }

int RunMoments(const MomentsArgs& a) {
  const Intrinsics k{a.fx, a.fy, a.cx, a.cy};
  ValidateIntrinsics(k);
  CheckFinite("--plane", a.plane);
  CheckFinite("--zstar", {a.zstar});
  if (!(a.zstar > 0)) throw InputError("--zstar: must be positive, got " + std::to_string(a.zstar));
  Plane plane{0, 0, 1 / a.zstar};
  if (!a.plane.empty()) plane = {a.plane[0], a.plane[1], a.plane[2]};
  MomentOptions opt;  // I / 255 and dA = 1 / (fx fy): ViSP's fromImage convention
  opt.order = std::max(a.order, kFeatureMomentOrder);
  const GrayImage image = ReadGrayImage(a.image);
  const Moments m = ComputeMoments(image, k, opt);
  if (!(m(0, 0) > 0)) throw InputError(a.image + ": the image has zero intensity (m00 = 0)");
  double area_star = m(0, 0);
  if (!a.desired.empty()) {
    const Moments md = ComputeMoments(ReadGrayImage(a.desired), k, opt);
    if (!(md(0, 0) > 0)) {
      throw InputError(a.desired + ": the image has zero intensity (m00 = 0)");
    }
    area_star = md(0, 0);
  }
  const FeatureInput in = MakeFeatureInput(m, plane, a.zstar, area_star);
  const FeatureVector f = StackFeatures(PaperFeatureNames(), in);
  const std::vector<std::string>& names = f.names;

  nlohmann::json out, moments, centred, features, interaction = nlohmann::json::array();
  for (int p = 0; p <= a.order; ++p)
    for (int q = 0; p + q <= a.order; ++q) {
      moments[Key(p, q)] = m(p, q);
      if (p + q <= in.mu.order()) centred[Key(p, q)] = in.mu(p, q).v;
    }
  for (size_t i = 0; i < names.size(); ++i) {
    features[names[i]] = f.s(i);
    std::vector<double> row(6);
    for (int k = 0; k < 6; ++k) row[k] = f.L(i, k);  // L is column-major: copy entry by entry
    interaction.push_back(row);
  }
  out["image"] = a.image;
  out["intrinsics"] = {{"fx", a.fx}, {"fy", a.fy}, {"cx", a.cx}, {"cy", a.cy}};
  out["plane"] = {{"A", plane.A}, {"B", plane.B}, {"C", plane.C}};
  out["zstar"] = a.zstar;
  out["convention"] = "I/255, dA = 1/(fx*fy), x = (u-cx)/fx, y = (v-cy)/fy";
  out["moments"] = moments;
  out["centered"] = centred;
  out["features"] = features;
  out["interaction_rows"] = names;
  out["interaction"] = interaction;
  std::printf("%s\n", out.dump(2).c_str());
  return kExitOk;
}

}  // namespace

CommandAction AddMomentsCommand(CLI::App& app) {
  auto a = std::make_shared<MomentsArgs>();
  CLI::App* c = app.add_subcommand("moments", "Photometric moments, features and L of an image");
  c->add_option("image", a->image, "PNG, PGM or JPEG image (colour is converted to gray)")
      ->required();
  c->add_option("--fx", a->fx, "focal length in pixels along u")->required();
  c->add_option("--fy", a->fy, "focal length in pixels along v")->required();
  c->add_option("--cx", a->cx, "principal point u")->required();
  c->add_option("--cy", a->cy, "principal point v")->required();
  c->add_option("--order", a->order, "highest order p+q of the printed moments")
      ->check(CLI::Range(0, 12));
  c->add_option("--plane", a->plane, "plane 1/Z = A x + B y + C (default 0 0 1/zstar)")
      ->expected(3);
  c->add_option("--desired", a->desired, "desired image: its m00 is a* in an = Z* sqrt(a*/a)");
  c->add_option("--zstar", a->zstar, "desired depth Z* in metres (default 1)");
  return [a] { return RunMoments(*a); };
}

}  // namespace pmvs::app
