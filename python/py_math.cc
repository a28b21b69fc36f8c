// pmvs.Intrinsics, pmvs.moments, pmvs.features, pmvs.luminance: the math core on numpy images,
// with the conventions of `pmvs moments` (README, "pmvs moments"; docs/python.md).
#include <algorithm>

#include "core/error.h"
#include "features/feature.h"
#include "features/luminance.h"
#include "moments/moments.h"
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

py::dict MomentsDict(const py::object& array, double fx, double fy, double cx, double cy,
                     int order) {
  const Intrinsics k{fx, fy, cx, cy};
  ValidateIntrinsics(k);
  const ImageArg image = ToImage(array, "image");
  const Moments m = MomentsOf(image, k, order);
  py::dict out;
  for (int p = 0; p <= order; ++p)
    for (int q = 0; p + q <= order; ++q) out[py::str(std::to_string(p) + std::to_string(q))] = m(p, q);
  return out;
}

py::tuple Features(const py::object& array, const Intrinsics& k, const py::object& desired,
                   const py::object& zstar_arg, const py::object& plane_arg,
                   const py::object& names_arg, const py::object& order_arg) {
  ValidateIntrinsics(k);
  const int order = order_arg.is_none() ? kFeatureMomentOrder : order_arg.cast<int>();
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

py::tuple Luminance(const py::object& array, const Intrinsics& k, const py::object& plane_arg,
                    int border) {
  ValidateIntrinsics(k);
  const Plane plane = ToPlane(plane_arg, "plane");
  const LuminanceFeature f = ComputeLuminance(GrayOf(ToImage(array, "image")), k, plane, border);
  // On the [0, 1] scale of the images given here (the laws work on 0..255).
  return py::make_tuple(py::cast(Eigen::VectorXd(f.s / 255.0)),
                        py::cast(Eigen::MatrixXd(f.L / 255.0)));
}

}  // namespace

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
  m.def("moments", &MomentsDict, py::arg("image"), py::arg("fx"), py::arg("fy"), py::arg("cx"),
        py::arg("cy"), py::arg("order") = 3,
        "The raw moments m_pq (eq. 1) for p + q <= order, keyed \"pq\" as `pmvs moments`.");
  m.def("features", &Features, py::arg("image"), py::arg("k"), py::arg("desired") = py::none(),
        py::arg("zstar") = py::none(), py::arg("plane") = py::none(),
        py::arg("names") = py::none(), py::arg("order") = py::none(),
        "(s, L, names): the moment features (default the paper's six) and their interaction "
        "matrix at plane (default (0, 0, 1/zstar)), as `pmvs moments`; desired is the desired "
        "image or its m00.");
  m.def("luminance", &Luminance, py::arg("image"), py::arg("k"), py::arg("plane"),
        py::arg("border") = 10,
        "(s, L): the pure-luminance feature (intensities in [0, 1]) and its interaction matrix.");
}

}  // namespace pmvs::python
