// Loads a pmvs MJCF scene with the target texture, size and pose chosen at run time
// (docs/testbed.md), or a world: an MJCF file without target_body, to which the robot is added
// (robot/world_scene.h, docs/3d_scenes.md). The XML stays a valid model on its own; the loader rewrites attributes of the
// elements named target_tex, target_mesh and target_body, and compiles the result from memory:
// nothing is written beside the scene or anywhere else (scene_loader.cc, CompileInMemory).
#pragma once
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "robot/target_surface.h"

namespace pmvs {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

struct SceneOptions {
  std::string scene_path;    // e.g. models/scene_plane.xml
  std::string texture_path;  // PNG; empty keeps the scene's own (square) texture
  double target_width = 0.4;  // metres along the target's x; height follows the PNG aspect
  // world_T_target: the target's frame (x right, y up in the texture, z out of the face).
  std::optional<Eigen::Isometry3d> target_pose;
  int msaa = 0;              // m->vis.quality.offsamples
  int offwidth = 640;        // m->vis.global.offwidth / offheight: the largest render size
  int offheight = 480;
  // The robot: the models/ file that replaces the scene's <include file="gantry.xml"/>
  // (robot/robot_list.inc). "gantry.xml" keeps the scene as written.
  std::string robot_mjcf = "gantry.xml";
  // target.shape: the plane keeps the scene's slab; another shape replaces the target mesh's
  // vertices, normals, texture coordinates and faces (robot/target_surface.h).
  TargetShape target_shape;
};

struct Scene {
  ModelPtr model;
  DataPtr data;  // after mj_forward at qpos0
  int camera_id = -1;  // the camera named "camera"
  int site_id = -1;    // the site named "optical_center"
  double target_width = 0, target_height = 0;  // metres
  std::string compile_warning;  // MuJoCo's compiler warning text, empty when there was none
  // A world (robot/world_scene.h): any MJCF file without target_body, with the robot added, and
  // its desired camera (world_T_camera, CV frame); target_width/height are 0 (no pmvs target).
  bool world = false;
  std::optional<Eigen::Isometry3d> desired_camera;
};

// Throws InputError (one line, naming the file) for a missing scene or texture, a texture that is
// not a PNG, an MJCF compile error (MuJoCo's message included), or a missing camera/site; for a
// world, a missing desired_camera or a target.shape other than the plane.
Scene LoadScene(const SceneOptions& options);

// Compiles an MJCF file as is (no rewriting); same errors as LoadScene.
ModelPtr LoadModel(const std::string& path, std::string* compile_warning = nullptr);

// Throws SetupError listing the MuJoCo warnings (d->warning[i].number != 0) raised so far.
void CheckNoWarnings(const mjModel* m, const mjData* d);

// Width and height of a PNG from its header; InputError if it is not a readable PNG.
void PngSize(const std::string& path, int* width, int* height);

}  // namespace pmvs
