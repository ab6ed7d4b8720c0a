#include "infosched/util/option_keys.hpp"

namespace infosched {

std::string option_table_rows(const std::vector<std::pair<std::string, ParameterSpec>>& rows) {
  std::string out = "| key | default | allowed | meaning |\n|---|---|---|---|\n";
  for (const auto& [path, spec] : rows) {
    const std::string value = spec.default_value ? format_value(*spec.default_value) : "required";
    out += "| `" + path + "` | " + value + " | " + spec.allowed() + " | " + spec.doc + " |\n";
  }
  return out;
}

}  // namespace infosched
