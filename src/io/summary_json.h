// JSON files (summary.json and friends), written atomically.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace pmvs {

// Pretty-printed (2-space indent) with a final newline. Non-finite numbers are written as null,
// which is what nlohmann::json does for NaN and infinities; invalid UTF-8 in strings is replaced
// rather than thrown on. Throws InputError naming the file if it cannot be written.
void WriteJsonAtomic(const std::string& path, const nlohmann::json& value);

}  // namespace pmvs
