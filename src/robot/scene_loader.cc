#include "robot/scene_loader.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "core/error.h"
#include "io/share_dir.h"
#include "robot/world_scene.h"

namespace pmvs {
namespace fs = std::filesystem;
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read scene file " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `value` as the text of a double-quoted XML attribute (XML 1.0, section 2.4 and 3.3.3): the five
// markup characters as entities, and tab, newline and carriage return as character references,
// so that the parser gives back exactly `value` (a file name holding `"` cannot add attributes).
std::string EscapeAttribute(const std::string& value) {
  std::string out;
  for (const char c : value) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\t': out += "&#9;"; break;
      case '\n': out += "&#10;"; break;
      case '\r': out += "&#13;"; break;
      default: out += c;
    }
  }
  return out;
}

// Sets attribute `attr` of the element <tag name="name" ...> in the XML text (adds it if absent),
// to `value` escaped (EscapeAttribute). A plain text edit keeps comments and formatting; our
// models never put '>' inside attributes.
void SetAttribute(std::string* xml, const std::string& tag, const std::string& name,
                  const std::string& attr, const std::string& raw, const std::string& file) {
  const std::string value = EscapeAttribute(raw);
  const std::string key = "name=\"" + name + "\"";
  size_t pos = 0;
  while ((pos = xml->find("<" + tag, pos)) != std::string::npos) {
    const size_t end = xml->find('>', pos);
    if (end == std::string::npos) break;
    const std::string element = xml->substr(pos, end - pos);
    if (element.find(key) == std::string::npos) {
      pos = end;
      continue;
    }
    const std::string needle = " " + attr + "=\"";
    size_t a = element.find(needle);
    if (a == std::string::npos) {
      // Insert before the closing "/>" or ">".
      size_t insert_at = (end > 0 && (*xml)[end - 1] == '/') ? end - 1 : end;
      xml->insert(insert_at, " " + attr + "=\"" + value + "\"");
    } else {
      a += pos + needle.size();
      const size_t b = xml->find('"', a);
      xml->replace(a, b - a, value);
    }
    return;
  }
  throw InputError(file + ": no <" + tag + " name=\"" + name + "\"> to set " + attr + " on");
}

std::string Numbers(std::initializer_list<double> v) {
  std::ostringstream out;
  out.precision(17);
  for (double x : v) out << x << ' ';
  std::string s = out.str();
  s.pop_back();
  return s;
}

// The target slab's vertices: top face at z = 0, same order as in scene_plane.xml.
std::string TargetVertices(double w, double h) {
  const double x = w / 2, y = h / 2, z = -0.002;
  return Numbers({-x, -y, 0, x, -y, 0, x, y, 0, -x, y, 0, -x, -y, z, x, -y, z, x, y, z, -x, y, z});
}

// The robot slot of a scene is its <include file="gantry.xml"/>: a robot model's MJCF file stands
// in for it (docs/robot_models.md). The robot files live in models/, beside gantry.xml.
void ReplaceRobotInclude(std::string* xml, const std::string& robot_file, const std::string& file) {
  size_t pos = 0;
  while ((pos = xml->find("<include", pos)) != std::string::npos) {
    const size_t end = xml->find('>', pos);
    if (end == std::string::npos) break;
    const size_t a = xml->find("file=\"", pos);
    if (a != std::string::npos && a < end) {
      const size_t b = xml->find('"', a + 6);
      const std::string included = xml->substr(a + 6, b - a - 6);
      if (fs::path(included).filename() == "gantry.xml") {
        const std::string replacement =
            (fs::path(included).parent_path() / robot_file).string();
        xml->replace(a + 6, b - a - 6, replacement);
        return;
      }
    }
    pos = end;
  }
  throw InputError(file + ": no <include file=\"gantry.xml\"/> to replace with " + robot_file +
                   " (robot.model needs the scene's robot slot)");
}

ModelPtr Compile(const std::string& path, const mjVFS* vfs, const std::string& shown_name,
                 std::string* warning) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), vfs, error, sizeof(error));
  if (m == nullptr) {
    std::string msg = error;
    for (char& c : msg) if (c == '\n') c = ' ';
    throw InputError(shown_name + ": MJCF compile failed: " + msg);
  }
  if (warning != nullptr) *warning = error;  // a successful compile leaves its warnings here
  return ModelPtr(m);
}

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);  // frees the files' buffers
    delete vfs;
  }
};

// Compiles `xml`, the rewritten text of the scene file `path`, from memory: nothing is written to
// disk. MuJoCo 2.2.2's mj_loadXML(name, vfs, ...) takes the model's folder from the path part of
// `name`, and looks every file it reads (the model, each <include>, each mesh and texture) up in
// the virtual file system first, by its name without the path (mj_findFileVFS), then on disk
// relative to that folder. Only the rewritten scene is in the VFS, under a name of its own in the
// scene's folder, so includes and assets resolve from disk beside the scene as before, and no file
// the scene refers to can be mistaken for it (not even one with the scene's own name).
// A world (robot/world_scene.h) is compiled the same way, from a wrapper in the world's folder
// that includes the robot's and the slots' files, which are in the VFS too under names of their
// own (`extra`: name, text).
ModelPtr CompileInMemory(const std::string& xml, const std::string& path, std::string* warning,
                         const std::vector<std::pair<std::string, std::string>>& extra = {}) {
  if (xml.empty()) throw InputError("scene file " + path + " is empty");
  const std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);  // about 2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  const fs::path folder = fs::path(path).parent_path();
  auto add = [&](const std::string& name, const std::string& text) {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(text.size())) != 0)
      throw SetupError("cannot hold the rewritten scene " + path + " in MuJoCo's VFS");
    const int id = mj_findFileVFS(vfs.get(), name.c_str());
    std::copy(text.begin(), text.end(), static_cast<char*>(vfs->filedata[id]));
  };
  const std::string name =
      (folder / ("pmvs-in-memory-" + fs::path(path).filename().string())).string();
  add(name, xml);
  for (const auto& [file, text] : extra) add((folder / file).string(), text);
  return Compile(name, vfs.get(), path, warning);
}

// The world `path` with the robot model's file and the occluder slots (robot/world_scene.h).
ModelPtr CompileWorld(const SceneOptions& options, const std::string& xml, std::string* warning) {
  const std::string& path = options.scene_path;
  if (options.target_shape.kind != TargetShapeKind::kPlane)
    throw InputError(path + ": target.shape.kind shapes pmvs's own target; a world (a scene "
                     "without target_body) brings its own geometry");
  // A world's <compiler> holds for the robot too (MuJoCo reads every <compiler> first, the last
  // one winning): the robot files' angles are degrees.
  if (xml.find("angle=\"radian\"") != std::string::npos ||
      xml.find("angle='radian'") != std::string::npos)
    throw InputError(path + ": <compiler angle=\"radian\"> would apply to pmvs's robot too; "
                     "write the world's angles in degrees");
  const std::string robot = "pmvs-robot-" + options.robot_mjcf;
  const std::string slots = "pmvs-world-slots.xml";
  const std::string world = fs::path(path).filename().string();
  std::string lower = world;  // MuJoCo's VFS compares names without case
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == robot || lower == slots)
    throw InputError(path + ": a world's file name must not be " + world);
  try {
    return CompileInMemory(WorldWrapper(robot, slots, EscapeAttribute(world)), path, warning,
                           {{robot, ReadText(ShareFile("models/" + options.robot_mjcf))},
                            {slots, ReadText(ShareFile("models/world_slots.xml"))}});
  } catch (const InputError& e) {
    const std::string msg = e.what();
    if (msg.find("repeated name") == std::string::npos) throw;
    throw InputError(msg + " (a world must not reuse a name of pmvs's robot, " +
                     options.robot_mjcf + ", or of models/world_slots.xml)");
  }
}

Scene Finish(Scene scene, const SceneOptions& options);

}  // namespace

void PngSize(const std::string& path, int* width, int* height) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read texture " + path);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), sizeof(h));
  static const unsigned char kSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (in.gcount() != 24 || !std::equal(kSig, kSig + 8, h)) {
    throw InputError("texture " + path + " is not a PNG");
  }
  auto be32 = [&](int o) {
    return (std::uint32_t{h[o]} << 24) | (std::uint32_t{h[o + 1]} << 16) |
           (std::uint32_t{h[o + 2]} << 8) | std::uint32_t{h[o + 3]};
  };
  const std::uint32_t w = be32(16), ht = be32(20);
  // PNG allows 1 .. 2^31-1; 0 would divide the target height by zero below.
  if (w == 0 || ht == 0 || w > 0x7fffffffu || ht > 0x7fffffffu) {
    throw InputError("texture " + path + " has an invalid PNG size " + std::to_string(w) + "x" +
                     std::to_string(ht));
  }
  *width = static_cast<int>(w);
  *height = static_cast<int>(ht);
}

ModelPtr LoadModel(const std::string& path, std::string* compile_warning) {
  if (!fs::exists(path)) throw InputError("scene file " + path + " does not exist");
  return Compile(path, nullptr, path, compile_warning);
}

Scene LoadScene(const SceneOptions& options) {
  const std::string& path = options.scene_path;
  if (!fs::exists(path)) throw InputError("scene file " + path + " does not exist");
  std::string xml = ReadText(path);
  if (!(options.target_width > 0)) throw InputError("target width must be positive");
  Scene scene;
  if (xml.empty()) throw InputError("scene file " + path + " is empty");
  if (IsWorldText(xml)) {
    scene.model = CompileWorld(options, xml, &scene.compile_warning);
    scene.world = true;
    return Finish(std::move(scene), options);
  }
  scene.target_width = scene.target_height = options.target_width;  // the shipped PNGs are square
  if (!options.texture_path.empty()) {
    int tw = 0, th = 0;
    PngSize(options.texture_path, &tw, &th);
    SetAttribute(&xml, "texture", "target_tex", "file",
                 fs::absolute(options.texture_path).string(), path);
    scene.target_height = options.target_width * th / tw;
  }
  if (options.target_shape.kind == TargetShapeKind::kPlane) {
    SetAttribute(&xml, "mesh", "target_mesh", "vertex",
                 TargetVertices(scene.target_width, scene.target_height), path);
  } else {
    const TargetMeshText mesh =
        TargetMesh(options.target_shape, scene.target_width, scene.target_height);
    SetAttribute(&xml, "mesh", "target_mesh", "vertex", mesh.vertex, path);
    SetAttribute(&xml, "mesh", "target_mesh", "normal", mesh.normal, path);
    SetAttribute(&xml, "mesh", "target_mesh", "texcoord", mesh.texcoord, path);
    SetAttribute(&xml, "mesh", "target_mesh", "face", mesh.face, path);
    // The floor, the black border around the target, stays 3 mm below its lowest point.
    SetAttribute(&xml, "geom", "floor", "pos", Numbers({0, 0, mesh.min_z - 0.003}), path);
  }
  if (options.target_pose) {
    const Eigen::Vector3d p = options.target_pose->translation();
    const Eigen::Quaterniond q(options.target_pose->rotation());
    SetAttribute(&xml, "body", "target_body", "pos", Numbers({p.x(), p.y(), p.z()}), path);
    SetAttribute(&xml, "body", "target_body", "quat", Numbers({q.w(), q.x(), q.y(), q.z()}), path);
  }
  if (options.robot_mjcf != "gantry.xml") ReplaceRobotInclude(&xml, options.robot_mjcf, path);
  try {
    scene.model = CompileInMemory(xml, path, &scene.compile_warning);
  } catch (const InputError& e) {
    // A texture that passes PngSize but does not decode fails inside MuJoCo's compiler, whose
    // message names only the scene and "target_tex": name the file too.
    const std::string msg = e.what();
    if (!options.texture_path.empty() && msg.find("target_tex") != std::string::npos)
      throw InputError(msg + " (texture " + options.texture_path + ")");
    throw;
  }

  return Finish(std::move(scene), options);
}

namespace {

// The camera, the site, the render size and the data of a compiled scene or world.
Scene Finish(Scene scene, const SceneOptions& options) {
  const std::string& path = options.scene_path;
  mjModel* m = scene.model.get();
  scene.camera_id = mj_name2id(m, mjOBJ_CAMERA, "camera");
  scene.site_id = mj_name2id(m, mjOBJ_SITE, "optical_center");
  if (scene.camera_id < 0) throw InputError(path + ": no camera named 'camera'");
  if (scene.site_id < 0) throw InputError(path + ": no site named 'optical_center'");
  m->vis.quality.offsamples = options.msaa;
  m->vis.global.offwidth = options.offwidth;
  m->vis.global.offheight = options.offheight;
  scene.data = DataPtr(mj_makeData(m));
  mj_forward(m, scene.data.get());
  if (scene.world) {
    // MuJoCo's near clip plane is znear times the model's extent, which a world's floor plane can
    // make metres: it is brought to 1 cm at most, so that geometry in front of the camera is seen.
    m->vis.map.znear = std::min<float>(m->vis.map.znear, static_cast<float>(0.01 / m->stat.extent));
    scene.desired_camera = DesiredCameraPose(m, scene.data.get());
    if (!scene.desired_camera)
      throw InputError(path + ": a world needs a camera or site named desired_camera (or is a "
                       "pmvs scene missing its target_body)");
    AimOverview(m, scene.data.get(), *scene.desired_camera, RobotRootBody(m, scene.site_id));
    mj_forward(m, scene.data.get());
  }
  return scene;
}

}  // namespace

void CheckNoWarnings(const mjModel* m, const mjData* d) {
  std::string list;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number != 0) {
      list += " warning " + std::to_string(i) + " x" + std::to_string(d->warning[i].number) +
              " (info " + std::to_string(d->warning[i].lastinfo) + ")";
    }
  }
  if (!list.empty()) throw SetupError("MuJoCo raised warnings:" + list);
}

}  // namespace pmvs
