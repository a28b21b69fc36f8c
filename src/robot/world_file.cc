#include "robot/world_file.h"

#include <fstream>
#include <sstream>

namespace pmvs {

bool IsWorldText(const std::string& xml) {
  return xml.find("name=\"target_body\"") == std::string::npos &&
         xml.find("name='target_body'") == std::string::npos;
}

bool IsWorldFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  return IsWorldText(ss.str());
}

}  // namespace pmvs
