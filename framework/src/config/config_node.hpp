#pragma once
// A YAML node that knows where it came from: file, line, column and key path.
// Every accessor fails with a ConfigError naming all four and what is allowed.
// Private to the core library: yaml-cpp does not leak into the public API.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "infosched/errors.hpp"
#include "infosched/parameters/parameter.hpp"
#include "infosched/parameters/option_keys.hpp"

namespace infosched::config {

class ConfigNode {
 public:
  ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string key_path);

  // Parses `file`: errors for a missing file, a directory, an empty file,
  // invalid YAML (with the parser's line and column) and a non-mapping top level.
  static ConfigNode load_file(const std::filesystem::path& file);
  // Parses YAML text (for tests and embedded configs); `name` stands for the file.
  static ConfigNode load_string(const std::string& text, const std::string& name);

  SourceLocation where() const;
  const std::string& key_path() const { return key_path_; }
  const std::string& file() const { return *file_; }
  [[noreturn]] void fail(const std::string& problem) const;

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_null() const { return node_.IsNull(); }

  // Mapping access. Fail if this node is not a mapping.
  void expect_map() const;
  // Fails on a key not in `allowed` (with "did you mean" and the allowed list)
  // and on a key given twice.
  void allow_keys(std::initializer_list<std::string_view> allowed) const;
  void allow_keys(const std::vector<std::string>& allowed) const;
  std::optional<ConfigNode> get(std::string_view key) const;
  ConfigNode require(std::string_view key) const;
  std::vector<std::pair<std::string, ConfigNode>> entries() const;

  // Sequence access. Fails if this node is not a sequence.
  std::vector<ConfigNode> items() const;

  // Scalar conversions; fail with what was expected and what was found.
  double as_real() const;
  std::int64_t as_integer() const;
  bool as_bool() const;
  std::string as_string() const;
  std::vector<double> as_real_list() const;

  // Value conversions with range checks, for the framework's own keys.
  double real(std::string_view key, double fallback, std::optional<double> min = {},
              std::optional<double> max = {}) const;
  std::int64_t integer(std::string_view key, std::int64_t fallback,
                       std::optional<std::int64_t> min = {},
                       std::optional<std::int64_t> max = {}) const;
  std::string string(std::string_view key, std::string fallback) const;
  // A required real in [min, max].
  double required_real(std::string_view key, std::optional<double> min = {},
                       std::optional<double> max = {}) const;

 private:
  std::string describe_found() const;
  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string key_path_;
};

// `value` read as the type `spec` declares and checked against its range;
// fails at the value's location with what is allowed.
ParameterValue value_from_yaml(const ConfigNode& value, const ParameterSpec& spec);

// The options of one section of a core-config block (util/option_keys.hpp)
// given in the mapping `node`, set into `options`; keys not given keep their
// value, and a required key missing fails. `others` are the other keys the
// mapping may hold (its sub-sections and what is read elsewhere); any other
// key fails, with "did you mean".
template <typename Options>
void read_options(const ConfigNode& node, const std::vector<OptionKey<Options>>& keys, const std::string& section,
                  Options& options, const std::vector<std::string>& others = {}) {
  node.expect_map();
  std::vector<std::string> allowed;
  for (const auto& key : keys) {
    if (key.section == section) allowed.push_back(key.spec.name);
  }
  allowed.insert(allowed.end(), others.begin(), others.end());
  node.allow_keys(allowed);
  for (const auto& key : keys) {
    if (key.section != section) continue;
    if (auto value = node.get(key.spec.name)) {
      key.set(options, value_from_yaml(*value, key.spec));
    } else if (key.required()) {
      node.require(key.spec.name);  // fails: "missing required key"
    }
  }
}

// The parameters of a plugin from its `params:` mapping (may be absent),
// validated against the plugin's schema: unknown, missing, mistyped and
// out-of-range parameters fail with the offending key's location. `owner` is
// the node holding `params:`, for the location of a missing parameter.
ParameterSet parameters_from_yaml(const ParameterSchema& schema,
                                  const std::optional<ConfigNode>& params,
                                  const ConfigNode& owner, const std::string& plugin_label);

}  // namespace infosched::config
