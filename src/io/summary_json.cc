#include "io/summary_json.h"

#include "io/atomic_file.h"

namespace pmvs {

void WriteJsonAtomic(const std::string& path, const nlohmann::json& value) {
  std::string text =
      value.dump(2, ' ', /*ensure_ascii=*/false, nlohmann::json::error_handler_t::replace);
  text += '\n';
  WriteFileAtomic(path, text);
}

}  // namespace pmvs
