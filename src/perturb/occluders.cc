// Moving occluders: the scene pre-declares mocap bodies "occluder0".."occluderN-1", each with one
// geom of the same name (MuJoCo 2.2 cannot add bodies at run time). A used slot gets the
// occluder's geom type, size and colour; unused slots stay far outside the view. A slot whose scene
// declares a material "occluderN_mat" (matte: scene_plane.xml) keeps it, with the occluder's
// colour; otherwise the geom renders without a material (MuJoCo's default specular 0.5).
#include <algorithm>
#include <string>

#include "core/error.h"
#include "perturb/perturbation.h"
#include "perturb/perturbed_world.h"
#include "perturb/perturbations.h"
#include "schema/fields.h"

namespace pmvs {

const std::vector<std::pair<std::string, OccluderShape>>& OccluderShapeNames() {
  static const std::vector<std::pair<std::string, OccluderShape>> names = {
      {"box", OccluderShape::kBox}, {"sphere", OccluderShape::kSphere},
      {"cylinder", OccluderShape::kCylinder}};
  return names;
}
namespace {

const double kHidden[3] = {0.0, 0.0, -1000.0};  // far beyond zfar, below the floor
std::string SlotName(int i) { return "occluder" + std::to_string(i); }

// The occluders in the mocap slots "occluder0".."occluderN-1" of the scene: hidden for the desired
// image, along their paths during the run (unused slots hidden).
class OccluderSet : public Perturbation {
 public:
  OccluderSet(const std::vector<Occluder>& occluders, mjModel* m);
  void ApplyTeach(PerturbedWorld* w) override;
  void ApplyWorld(PerturbedWorld* w, double t) override;
  static int CountSlots(const mjModel* m);

 private:
  void Place(mjModel* m, mjData* d, int slot, const double pos[3]) const;
  std::vector<Occluder> occluders_;
  std::vector<int> body_, geom_, mocap_;
};

// Linear interpolation along a path, held at the ends.
Eigen::Vector3d PathPosition(const std::vector<OccluderWaypoint>& path, double t) {
  if (path.empty()) return Eigen::Vector3d(kHidden[0], kHidden[1], kHidden[2]);
  if (t <= path.front().t_s) return path.front().position_m;
  for (size_t i = 1; i < path.size(); ++i) {
    if (t < path[i].t_s) {
      const double w = (t - path[i - 1].t_s) / (path[i].t_s - path[i - 1].t_s);
      return path[i - 1].position_m + w * (path[i].position_m - path[i - 1].position_m);
    }
  }
  return path.back().position_m;
}

int OccluderSet::CountSlots(const mjModel* m) {
  int n = 0;
  while (true) {
    const int b = mj_name2id(m, mjOBJ_BODY, SlotName(n).c_str());
    if (b < 0 || m->body_mocapid[b] < 0 || mj_name2id(m, mjOBJ_GEOM, SlotName(n).c_str()) < 0)
      break;
    ++n;
  }
  return n;
}

OccluderSet::OccluderSet(const std::vector<Occluder>& occluders, mjModel* m)
    : occluders_(occluders) {
  const int slots = CountSlots(m);
  if (static_cast<int>(occluders.size()) > slots) {
    throw InputError("perturbations.occluders: " + std::to_string(occluders.size()) +
                     " occluders, but the scene has " + std::to_string(slots) +
                     " occluder slots (mocap bodies occluder0..)");
  }
  for (int i = 0; i < slots; ++i) {
    const int b = mj_name2id(m, mjOBJ_BODY, SlotName(i).c_str());
    body_.push_back(b);
    geom_.push_back(mj_name2id(m, mjOBJ_GEOM, SlotName(i).c_str()));
    mocap_.push_back(m->body_mocapid[b]);
  }
  for (size_t i = 0; i < occluders.size(); ++i) {
    const Occluder& o = occluders[i];
    const int g = geom_[i];
    m->geom_type[g] = o.shape == OccluderShape::kSphere     ? mjGEOM_SPHERE
                      : o.shape == OccluderShape::kCylinder ? mjGEOM_CYLINDER
                                                            : mjGEOM_BOX;
    for (int c = 0; c < 3; ++c) m->geom_size[3 * g + c] = o.size(c);
    for (int c = 0; c < 4; ++c) m->geom_rgba[4 * g + c] = static_cast<float>(o.rgba(c));
    m->geom_rbound[g] = o.size.norm();
    const int mat = mj_name2id(m, mjOBJ_MATERIAL, (SlotName(static_cast<int>(i)) + "_mat").c_str());
    m->geom_matid[g] = mat;
    if (mat >= 0) {
      for (int c = 0; c < 4; ++c) m->mat_rgba[4 * mat + c] = static_cast<float>(o.rgba(c));
    }
  }
}

void OccluderSet::Place(mjModel* m, mjData* d, int slot, const double pos[3]) const {
  // Mocap target for the next physics step, and the kinematics the renderer reads now (a mocap
  // body's geom sits at its origin), so no mj_forward is needed between physics and render.
  for (int c = 0; c < 3; ++c) {
    d->mocap_pos[3 * mocap_[slot] + c] = pos[c];
    d->xpos[3 * body_[slot] + c] = pos[c];
    d->geom_xpos[3 * geom_[slot] + c] = pos[c] + m->geom_pos[3 * geom_[slot] + c];
  }
}

void OccluderSet::ApplyTeach(PerturbedWorld* w) {
  for (size_t i = 0; i < body_.size(); ++i) Place(w->m, w->d, static_cast<int>(i), kHidden);
}

void OccluderSet::ApplyWorld(PerturbedWorld* w, double t) {
  mjModel* m = w->m;
  mjData* d = w->d;
  for (size_t i = 0; i < body_.size(); ++i) {
    if (i < occluders_.size()) {
      const Eigen::Vector3d p = PathPosition(occluders_[i].path, t);
      Place(m, d, static_cast<int>(i), p.data());
    } else {
      Place(m, d, static_cast<int>(i), kHidden);
    }
  }
}

void WaypointFields(FieldVisitor& v, std::vector<OccluderWaypoint>& path, std::size_t i) {
  OccluderWaypoint& w = path[i];
  v.Double("t_s", w.t_s, NonNegative());
  v.Vector("position_m", w.position_m, AnyFinite());
  v.Require("position_m", "is required");
  v.Check(i == 0 || w.t_s > path[i - 1].t_s, "t_s", "must be later than the previous waypoint's");
}

void OccluderFields(FieldVisitor& v, Occluder& o) {
  v.Enum("shape", o.shape, OccluderShapeNames());
  v.Vector("size", o.size, Positive());
  v.Vector("rgba", o.rgba, Fraction());
  ListRule waypoints;
  waypoints.min_items = 1;
  waypoints.required = true;
  waypoints.too_few = "needs at least one waypoint {t_s, position_m}";
  v.ListOf("path", o.path, waypoints, [&](FieldVisitor& p, OccluderWaypoint&, std::size_t i) {
    WaypointFields(p, o.path, i);
  });
}

}  // namespace

void OccluderFields(FieldVisitor& v, const std::string& name, std::vector<Occluder>& occluders) {
  v.ListOf(name, occluders, {},
           [](FieldVisitor& o, Occluder& occluder, std::size_t) { OccluderFields(o, occluder); });
}

std::unique_ptr<Perturbation> MakeOccluders(const Perturbations& p, const PerturbationContext&,
                                            PerturbedWorld* w) {
  if (p.occluders.empty() && w == nullptr) return nullptr;
  RequireWorld(w, "occluders");
  return std::make_unique<OccluderSet>(p.occluders, w->m);
}

}  // namespace pmvs
