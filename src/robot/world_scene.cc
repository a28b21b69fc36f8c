#include "robot/world_scene.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "robot/camera_pose.h"

namespace pmvs {
namespace {

// The direction, in the world frame, of the ray through the normalised image point (u, v) in
// [-1, 1]^2 of a camera at world_T_camera (CV frame, z forward).
Eigen::Vector3d ViewRay(const Eigen::Isometry3d& world_T_camera, double fovy_deg, double aspect,
                        double u, double v) {
  const double ty = std::tan(fovy_deg * M_PI / 360.0);
  return (world_T_camera.linear() * Eigen::Vector3d(u * ty * aspect, v * ty, 1.0)).normalized();
}

constexpr int kGrid = 5;  // rays per side of the view grid
// The geom groups MuJoCo renders by default (mjv_defaultOption: 0, 1 and 2): a world's collision
// geoms, often in group 3, are not what the camera sees.
constexpr mjtByte kRenderedGroups[mjNGROUP] = {1, 1, 1, 0, 0, 0};

// The occluder slots of models/world_slots.xml, which pass through the view.
bool OccluderSlot(const mjModel* m, int body) {
  const char* name = mj_id2name(m, mjOBJ_BODY, body);
  return name != nullptr && std::strncmp(name, "occluder", 8) == 0 && m->body_mocapid[body] >= 0;
}

}  // namespace

std::string WorldWrapper(const std::string& robot_name, const std::string& slots_name,
                         const std::string& world_file) {
  // The robot and the slots come first, so that the world's own <compiler>, <visual> and
  // <option> settings are the ones that hold where they differ.
  return "<mujoco model=\"pmvs-world\">\n  <include file=\"" + robot_name +
         "\"/>\n  <include file=\"" + slots_name + "\"/>\n  <include file=\"" + world_file +
         "\"/>\n</mujoco>\n";
}

std::optional<Eigen::Isometry3d> DesiredCameraPose(const mjModel* m, const mjData* d) {
  const int cam = mj_name2id(m, mjOBJ_CAMERA, "desired_camera");
  if (cam >= 0) return CameraPoseFromCamera(d, cam);
  const int site = mj_name2id(m, mjOBJ_SITE, "desired_camera");
  if (site >= 0) return CameraPoseFromSite(d, site);
  return std::nullopt;
}

double RayDistance(const mjModel* m, const mjData* d, const Eigen::Vector3d& origin,
                   const Eigen::Vector3d& direction, int exclude, int* geom) {
  // mj_ray excludes one body only: a hit on the robot, or on an occluder slot (which passes
  // through the view), is stepped over and the ray cast again from just beyond it.
  Eigen::Vector3d p = origin;
  double travelled = 0;
  for (int tries = 0; tries < 16; ++tries) {
    int g = -1;
    const mjtNum x = mj_ray(m, d, p.data(), direction.data(), kRenderedGroups, 1, -1, &g);
    if (g < 0 || x < 0) break;
    const int body = m->geom_bodyid[g];
    if (m->body_rootid[body] != exclude && !OccluderSlot(m, body)) {
      if (geom != nullptr) *geom = g;
      return travelled + x;
    }
    const double step = x + 1e-6;
    p += step * direction;
    travelled += step;
  }
  if (geom != nullptr) *geom = -1;
  return -1;
}

double NearestInView(const mjModel* m, const mjData* d, const Eigen::Isometry3d& world_T_camera,
                     double fovy_deg, double aspect, int exclude) {
  double nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const double u = -1 + 2.0 * j / (kGrid - 1), v = -1 + 2.0 * i / (kGrid - 1);
      const double x = RayDistance(m, d, world_T_camera.translation(),
                                   ViewRay(world_T_camera, fovy_deg, aspect, u, v), exclude);
      if (x >= 0) nearest = std::min(nearest, x);
    }
  }
  return nearest;
}

bool InsideGeometry(const mjModel* m, const mjData* d, const Eigen::Vector3d& origin, int exclude) {
  int first = -2;
  for (int x = -1; x <= 1; ++x) {
    for (int y = -1; y <= 1; ++y) {
      for (int z = -1; z <= 1; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        int g = -1;
        // Slightly off the lattice directions: a ray through a box's edge or corner can pass
        // between its faces' tests.
        const Eigen::Vector3d dir(x + 0.013, y + 0.029, z + 0.007);
        RayDistance(m, d, origin, dir.normalized(), exclude, &g);
        if (g < 0 || (first != -2 && g != first)) return false;
        first = g;
      }
    }
  }
  return true;
}

bool TextureInView(const mjModel* m, const mjData* d, const Eigen::Isometry3d& world_T_camera,
                   double fovy_deg, double aspect, int exclude) {
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const double u = -1 + 2.0 * j / (kGrid - 1), v = -1 + 2.0 * i / (kGrid - 1);
      int g = -1;
      RayDistance(m, d, world_T_camera.translation(),
                  ViewRay(world_T_camera, fovy_deg, aspect, u, v), exclude, &g);
      if (g >= 0 && m->geom_matid[g] >= 0 && m->mat_texid[m->geom_matid[g]] >= 0) return true;
    }
  }
  return false;
}

void AimOverview(mjModel* m, const mjData* d, const Eigen::Isometry3d& world_T_desired,
                 int exclude) {
  const int cam = mj_name2id(m, mjOBJ_CAMERA, "pmvs_overview");
  const Eigen::Vector3d axis = world_T_desired.linear().col(2);
  const double z = RayDistance(m, d, world_T_desired.translation(), axis, exclude);
  if (cam < 0 || !(z > 0)) return;
  const Eigen::Vector3d p = world_T_desired.translation() + z * axis;  // what the view centres
  // Back along the axis, turned 40 degrees towards the world's up (or the camera's -y when the
  // axis is vertical), 2.5 Z* away.
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - axis.dot(Eigen::Vector3d::UnitZ()) * axis;
  if (up.norm() < 1e-6) up = -world_T_desired.linear().col(1);
  up.normalize();
  const double a = 40 * M_PI / 180;
  const Eigen::Vector3d eye = p + 2.5 * z * (-std::cos(a) * axis + std::sin(a) * up);
  const Eigen::Vector3d forward = (p - eye).normalized();
  Eigen::Vector3d side = forward.cross(Eigen::Vector3d::UnitZ());
  if (side.norm() < 1e-6) {  // looking straight down: the desired camera's x, made square to it
    side = world_T_desired.linear().col(0);
    side -= side.dot(forward) * forward;
  }
  const Eigen::Vector3d x = side.normalized();
  Eigen::Matrix3d R;  // a MuJoCo camera: x right, y up, looking along -z
  R.col(0) = x;
  R.col(2) = -forward;
  R.col(1) = R.col(2).cross(x);
  const Eigen::Quaterniond q(R);
  for (int i = 0; i < 3; ++i) m->cam_pos[3 * cam + i] = eye[i];
  m->cam_quat[4 * cam + 0] = q.w();
  m->cam_quat[4 * cam + 1] = q.x();
  m->cam_quat[4 * cam + 2] = q.y();
  m->cam_quat[4 * cam + 3] = q.z();
}

int RobotRootBody(const mjModel* m, int site) {
  return site < 0 ? -1 : m->body_rootid[m->site_bodyid[site]];
}

}  // namespace pmvs
