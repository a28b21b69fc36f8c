// Where pmvs finds the files it ships (models/, scenarios/, textures/, scripts/): the "share"
// folder. Scenario paths such as "models/scene_plane.xml" are looked up there after the scenario
// file's own folder (scenarios/README.md, "Files").
//
// In order:
//   1. $PMVS_SHARE_DIR, when set and not empty (a program linking pmvs::sim from elsewhere);
//   2. a build tree: the file "pmvs-share-dir" next to the executable, written at configure time,
//      holding the source tree's path (cmake --install does not install it);
//   3. an install: <folder of the executable>/../share/pmvs, from /proc/self/exe, so a prefix
//      that is moved as a whole keeps working.
// The executable's path, not the working folder, decides: a run works from any folder.
#pragma once
#include <string>

namespace pmvs {

// The share folder, or "" when none of the above exists. Found once per process.
const std::string& ShareDir();

// For a library loaded by a program that is not pmvs (the Python module, python/): its own folder
// stands for the executable's in 2. and 3., and to_prefix is the path from that folder to the
// install prefix ("..", for bin/). Call it before the first ShareDir().
void SetShareDirAnchor(const std::string& folder, const std::string& to_prefix);

// ShareDir()/relative, which must be a regular file; throws SetupError saying where pmvs looked.
std::string ShareFile(const std::string& relative);

// Where ShareDir() looked, for error messages ("$PMVS_SHARE_DIR, X or Y").
std::string ShareDirCandidates();

}  // namespace pmvs
