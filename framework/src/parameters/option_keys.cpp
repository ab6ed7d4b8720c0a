#include "infosched/parameters/option_keys.hpp"

namespace infosched {

std::string option_table_rows(const std::vector<OptionRow>& rows) {
  std::string out = "| key | default | allowed | meaning |\n|---|---|---|---|\n";
  for (const auto& row : rows) {
    const ParameterSpec& spec = row.spec;
    const std::string value = !row.default_note.empty() ? row.default_note
                              : spec.default_value      ? format_value(*spec.default_value)
                                                        : "required";
    out += "| `" + row.path + "` | " + value + " | " + spec.allowed() + " | " + spec.doc + " |\n";
  }
  return out;
}

}  // namespace infosched
