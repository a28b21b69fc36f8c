// pmvs.Intrinsics, pmvs.moments, pmvs.features, pmvs.luminance: the math core on numpy images,
// with the conventions of `pmvs moments` (README, "pmvs moments"; docs/python.md).
#include <algorithm>
#include <climits>

#include "core/error.h"
#include "features/feature.h"
#include "features/luminance.h"
#include "moments/moments.h"
#include "py_args.h"
#include "py_common.h"

namespace pmvs::python {
namespace {

Moments MomentsOf(const ImageArg& image, const Intrinsics& k, int order) {
  MomentOptions opt;  // I in [0, 1] and dA = 1 / (fx fy), as `pmvs moments`
  opt.order = order;
  opt.intensity_scale = image.scale;
  return image.is8 ? ComputeMoments(image.view8(), k, opt) : ComputeMoments(image.gray, k, opt);
}

// m00 of an image that must have some intensity (the CLI's message).
double Area(const Moments& m, const std::string& what) {
  if (!(m(0, 0) > 0)) throw InputError(what + ": the image has zero intensity (m00 = 0)");
  return m(0, 0);
}

py::dict MomentsDict(const py::object& array, const py::object& k_arg, const py::object& order_arg,
                     const py::object& fx, const py::object& fy, const py::object& cx,
                     const py::object& cy) {
  const int order = static_cast<int>(IntArg(order_arg, "order", 0, 64));
  const Intrinsics k = IntrinsicsArg(k_arg, fx, fy, cx, cy, "pmvs.moments");
  ValidateIntrinsics(k);
  const ImageArg image = ToImage(array, "image");
  const Moments m = MomentsOf(image, k, order);
  py::dict out;
  for (int p = 0; p <= order; ++p)
    for (int q = 0; p + q <= order; ++q) out[py::str(std::to_string(p) + std::to_string(q))] = m(p, q);
  return out;
}

py::tuple Features(const py::object& array, const py::object& k_arg, const py::object& desired,
                   const py::object& zstar_arg, const py::object& plane_arg,
                   const py::object& names_arg, const py::object& order_arg,
                   const py::object& fx, const py::object& fy, const py::object& cx,
                   const py::object& cy) {
  const Intrinsics k = IntrinsicsArg(k_arg, fx, fy, cx, cy, "pmvs.features");
  ValidateIntrinsics(k);
  const int order =
      order_arg.is_none() ? kFeatureMomentOrder : static_cast<int>(IntArg(order_arg, "order", INT_MIN, INT_MAX));
  if (order < kFeatureMomentOrder || order > 12) {
    throw InputError("order: must be in " + std::to_string(kFeatureMomentOrder) +
                     "..12 (the features need moments of order 4), got " + std::to_string(order));
  }
  double zstar = 1;
  if (!zstar_arg.is_none()) zstar = zstar_arg.cast<double>();
  Plane plane;
  if (!plane_arg.is_none()) {
    plane = ToPlane(plane_arg, "plane");
    if (zstar_arg.is_none()) {
      if (!(plane.C > 0)) throw InputError("plane: C must be positive when zstar is not given");
      zstar = 1 / plane.C;
    }
  }
  if (!(zstar > 0) || !std::isfinite(zstar)) {
    throw InputError("zstar: must be positive, got " + std::to_string(zstar));
  }
  if (plane_arg.is_none()) plane = {0, 0, 1 / zstar};
  const std::vector<std::string> names =
      names_arg.is_none() ? PaperFeatureNames() : names_arg.cast<std::vector<std::string>>();
  for (const std::string& n : names) FindFeature(n);  // InputError naming the known ones
  const Moments m = MomentsOf(ToImage(array, "image"), k, order);
  double area_star = Area(m, "image");
  if (py::isinstance<py::float_>(desired) || py::isinstance<py::int_>(desired)) {
    area_star = desired.cast<double>();  // a* itself, the desired image's m00
    if (!(area_star > 0) || !std::isfinite(area_star)) {
      throw InputError("desired: the desired area m00* must be positive, got " +
                       std::to_string(area_star));
    }
  } else if (!desired.is_none()) {
    area_star = Area(MomentsOf(ToImage(desired, "desired"), k, order), "desired");
  }
  const FeatureVector f = StackFeatures(names, MakeFeatureInput(m, plane, zstar, area_star));
  return py::make_tuple(py::cast(Eigen::VectorXd(f.s)), py::cast(Eigen::MatrixXd(f.L)),
                        py::cast(f.names));
}

py::tuple Luminance(const py::object& array, const py::object& k_arg, const py::object& plane_arg,
                    const py::object& border_arg, const py::object& fx, const py::object& fy,
                    const py::object& cx, const py::object& cy) {
  const int border = static_cast<int>(IntArg(border_arg, "border", 0, INT_MAX));
  const Intrinsics k = IntrinsicsArg(k_arg, fx, fy, cx, cy, "pmvs.luminance");
  ValidateIntrinsics(k);
  const Plane plane = ToPlane(plane_arg, "plane");
  const LuminanceFeature f = ComputeLuminance(GrayOf(ToImage(array, "image")), k, plane, border);
  // On the [0, 1] scale of the images given here (the laws work on 0..255).
  return py::make_tuple(py::cast(Eigen::VectorXd(f.s / 255.0)),
                        py::cast(Eigen::MatrixXd(f.L / 255.0)));
}

}  // namespace

Intrinsics IntrinsicsArg(const py::object& k, const py::object& fx, const py::object& fy,
                         const py::object& cx, const py::object& cy, const std::string& what) {
  const bool any = !fx.is_none() || !fy.is_none() || !cx.is_none() || !cy.is_none();
  if (!k.is_none()) {
    if (any) throw InputError(what + ": give the intrinsics as k or as fx, fy, cx, cy, not both");
    if (!py::isinstance<Intrinsics>(k)) {
      throw InputError(what + ": k must be a pmvs.Intrinsics, got " +
                       std::string(py::str(k.get_type().attr("__name__"))));
    }
    return k.cast<Intrinsics>();
  }
  if (fx.is_none() || fy.is_none() || cx.is_none() || cy.is_none()) {
    throw InputError(what + ": the intrinsics are missing: k=pmvs.Intrinsics(...) or all of "
                     "fx=, fy=, cx=, cy=");
  }
  return Intrinsics{fx.cast<double>(), fy.cast<double>(), cx.cast<double>(), cy.cast<double>()};
}

void BindMath(py::module_& m) {
  py::class_<Intrinsics>(m, "Intrinsics", "Pinhole intrinsics: x = (u - cx) / fx, y = (v - cy) / fy")
      .def(py::init([](double fx, double fy, double cx, double cy) {
             return Intrinsics{fx, fy, cx, cy};
           }),
           py::arg("fx"), py::arg("fy"), py::arg("cx"), py::arg("cy"))
      .def_readwrite("fx", &Intrinsics::fx)
      .def_readwrite("fy", &Intrinsics::fy)
      .def_readwrite("cx", &Intrinsics::cx)
      .def_readwrite("cy", &Intrinsics::cy)
      .def("__repr__", [](const Intrinsics& k) {
        return "pmvs.Intrinsics(fx=" + std::to_string(k.fx) + ", fy=" + std::to_string(k.fy) +
               ", cx=" + std::to_string(k.cx) + ", cy=" + std::to_string(k.cy) + ")";
      });
  const auto none = py::none();
  m.def("moments", &MomentsDict, py::arg("image"), py::arg("k") = none, py::arg("order") = 3,
        py::kw_only(), py::arg("fx") = none, py::arg("fy") = none, py::arg("cx") = none,
        py::arg("cy") = none,
        "The raw moments m_pq (eq. 1) for p + q <= order, keyed \"pq\" as `pmvs moments`; the "
        "intrinsics as k=pmvs.Intrinsics or the shorthand fx=, fy=, cx=, cy=.");
  m.def("features", &Features, py::arg("image"), py::arg("k") = none, py::arg("desired") = none,
        py::arg("zstar") = none, py::arg("plane") = none, py::arg("names") = none,
        py::arg("order") = none, py::kw_only(), py::arg("fx") = none, py::arg("fy") = none,
        py::arg("cx") = none, py::arg("cy") = none,
        "(s, L, names): the moment features (default the paper's six) and their interaction "
        "matrix at plane (default (0, 0, 1/zstar)), as `pmvs moments`; desired is the desired "
        "image or its m00.");
  m.def("luminance", &Luminance, py::arg("image"), py::arg("k") = none, py::arg("plane") = none,
        py::arg("border") = 10, py::kw_only(), py::arg("fx") = none, py::arg("fy") = none,
        py::arg("cx") = none, py::arg("cy") = none,
        "(s, L): the pure-luminance feature (intensities in [0, 1]) and its interaction matrix.");
}

}  // namespace pmvs::python
