#include "config/config_node.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "infosched/util/suggest.hpp"

namespace infosched::config {

ConfigNode::ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file,
                       std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {}

static ConfigNode parse(const std::string& text, const std::string& name) {
  auto file = std::make_shared<const std::string>(name);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(SourceLocation{name, e.mark.line + 1, e.mark.column + 1, ""},
                      "invalid YAML: " + e.msg);
  }
  if (!root || root.IsNull()) {
    throw ConfigError(SourceLocation{name, 0, 0, ""}, "the file is empty; expected a mapping");
  }
  ConfigNode node(root, file, "");
  if (!root.IsMap()) node.fail("the top level must be a mapping of sections (key: value)");
  return node;
}

ConfigNode ConfigNode::load_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw ConfigError(SourceLocation{name, 0, 0, ""}, "no such file");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError(SourceLocation{name, 0, 0, ""}, "is a directory, expected a YAML file");
  }
  std::ifstream in(path);
  if (!in) throw ConfigError(SourceLocation{name, 0, 0, ""}, "cannot be read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), name);
}

ConfigNode ConfigNode::load_string(const std::string& text, const std::string& name) {
  return parse(text, name);
}

SourceLocation ConfigNode::where() const {
  const YAML::Mark mark = node_.Mark();
  const bool known = mark.line >= 0;
  return SourceLocation{*file_, known ? mark.line + 1 : 0, known ? mark.column + 1 : 0,
                        key_path_};
}

void ConfigNode::fail(const std::string& problem) const { throw ConfigError(where(), problem); }

std::string ConfigNode::describe_found() const {
  if (!node_ || node_.IsNull()) return "nothing (null)";
  if (node_.IsMap()) return "a mapping";
  if (node_.IsSequence()) return "a list";
  return "'" + node_.Scalar() + "'";
}

void ConfigNode::expect_map() const {
  if (!node_.IsMap()) fail("expected a mapping (key: value), got " + describe_found());
}

static std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

void ConfigNode::allow_keys(std::initializer_list<std::string_view> allowed) const {
  allow_keys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void ConfigNode::allow_keys(const std::vector<std::string>& names) const {
  expect_map();
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    ConfigNode key_node(kv.first, file_, child_path(key_path_, key));
    if (!seen.insert(key).second) key_node.fail("key given twice");
    if (std::find(names.begin(), names.end(), key) == names.end()) {
      const std::string hint = closest_match(key, names);
      key_node.fail("unknown key '" + key + "'" +
                    (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                    "; allowed keys: " + join(names));
    }
  }
}

std::optional<ConfigNode> ConfigNode::get(std::string_view key) const {
  expect_map();
  for (const auto& kv : node_) {
    if (kv.first.as<std::string>() == key) {
      return ConfigNode(kv.second, file_, child_path(key_path_, key));
    }
  }
  return std::nullopt;
}

ConfigNode ConfigNode::require(std::string_view key) const {
  auto child = get(key);
  if (!child) {
    ConfigNode(node_, file_, child_path(key_path_, key))
        .fail("missing required key '" + std::string(key) + "'");
  }
  return *child;
}

std::vector<std::pair<std::string, ConfigNode>> ConfigNode::entries() const {
  expect_map();
  std::vector<std::pair<std::string, ConfigNode>> out;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    out.emplace_back(key, ConfigNode(kv.second, file_, child_path(key_path_, key)));
  }
  return out;
}

std::vector<ConfigNode> ConfigNode::items() const {
  if (!node_.IsSequence()) fail("expected a list, got " + describe_found());
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], file_, key_path_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

double ConfigNode::as_real() const {
  if (!node_.IsScalar()) fail("expected a real number, got " + describe_found());
  const std::string& s = node_.Scalar();
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) {
    fail("expected a real number, got '" + s + "'");
  }
  if (!std::isfinite(value)) fail("expected a finite real number, got '" + s + "'");
  return value;
}

std::int64_t ConfigNode::as_integer() const {
  if (!node_.IsScalar()) fail("expected an integer, got " + describe_found());
  const std::string& s = node_.Scalar();
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) {
    fail("expected an integer, got '" + s + "'");
  }
  return value;
}

bool ConfigNode::as_bool() const {
  if (!node_.IsScalar()) fail("expected true or false, got " + describe_found());
  const std::string& s = node_.Scalar();
  if (s == "true") return true;
  if (s == "false") return false;
  fail("expected true or false, got '" + s + "'");
}

std::string ConfigNode::as_string() const {
  if (!node_.IsScalar()) fail("expected a string, got " + describe_found());
  return node_.Scalar();
}

std::vector<double> ConfigNode::as_real_list() const {
  if (!node_.IsSequence()) fail("expected a list of real numbers, got " + describe_found());
  std::vector<double> out;
  for (const auto& item : items()) out.push_back(item.as_real());
  return out;
}

static std::string bound_text(std::optional<double> min, std::optional<double> max) {
  std::ostringstream s;
  s.precision(12);
  if (min && max) {
    s << "in [" << *min << ", " << *max << "]";
  } else if (min) {
    s << ">= " << *min;
  } else if (max) {
    s << "<= " << *max;
  }
  return s.str();
}

double ConfigNode::real(std::string_view key, double fallback, std::optional<double> min,
                        std::optional<double> max) const {
  auto child = get(key);
  if (!child) return fallback;
  const double v = child->as_real();
  if ((min && v < *min) || (max && v > *max)) {
    child->fail("must be a real number " + bound_text(min, max) + ", got " + std::to_string(v));
  }
  return v;
}

std::int64_t ConfigNode::integer(std::string_view key, std::int64_t fallback,
                                 std::optional<std::int64_t> min,
                                 std::optional<std::int64_t> max) const {
  auto child = get(key);
  if (!child) return fallback;
  const std::int64_t v = child->as_integer();
  if ((min && v < *min) || (max && v > *max)) {
    child->fail("must be an integer " +
                bound_text(min ? std::optional<double>(static_cast<double>(*min)) : std::nullopt,
                           max ? std::optional<double>(static_cast<double>(*max)) : std::nullopt) +
                ", got " + std::to_string(v));
  }
  return v;
}

double ConfigNode::required_real(std::string_view key, std::optional<double> min,
                                 std::optional<double> max) const {
  require(key);
  return real(key, 0.0, min, max);
}

std::string ConfigNode::string(std::string_view key, std::string fallback) const {
  auto child = get(key);
  return child ? child->as_string() : fallback;
}

ParameterValue value_from_yaml(const ConfigNode& value, const ParameterSpec& spec) {
  ParameterValue v;
  try {
    switch (spec.type) {
      case ParameterType::kReal: v = value.as_real(); break;
      case ParameterType::kInteger: v = value.as_integer(); break;
      case ParameterType::kBoolean: v = value.as_bool(); break;
      case ParameterType::kString: v = value.as_string(); break;
      case ParameterType::kRealList: v = value.as_real_list(); break;
    }
  } catch (const ConfigError& e) {
    value.fail("expected " + spec.allowed() + "; " + e.problem());
  }
  const std::string problem = spec.check(v);
  if (!problem.empty()) value.fail(problem);
  return v;
}

ParameterSet parameters_from_yaml(const ParameterSchema& schema,
                                  const std::optional<ConfigNode>& params,
                                  const ConfigNode& owner, const std::string& plugin_label) {
  std::vector<std::string> names;
  for (const auto& s : schema) names.push_back(s.name);
  const std::string known = names.empty() ? "it takes no parameters" : "known: " + join(names);
  ParameterSet out;
  if (params && !params->is_null()) {
    params->expect_map();
    std::set<std::string> seen;
    for (const auto& [key, value] : params->entries()) {
      if (!seen.insert(key).second) value.fail("parameter given twice");
      const ParameterSpec* spec = find_parameter(schema, key);
      if (spec == nullptr) {
        const std::string hint = closest_match(key, names);
        value.fail("unknown parameter '" + key + "' for " + plugin_label +
                   (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + "; " + known);
      }
      out.set(key, value_from_yaml(value, *spec));
    }
  }
  for (const auto& spec : schema) {
    if (out.has(spec.name)) continue;
    if (spec.required()) {
      SourceLocation where = params ? params->where() : owner.where();
      where.key_path = (params ? params->key_path() : child_path(owner.key_path(), "params")) +
                       "." + spec.name;
      throw ConfigError(where, "missing required parameter '" + spec.name + "' of " +
                                   plugin_label + " (" + spec.allowed() + ")");
    }
    out.set(spec.name, *spec.default_value);
  }
  return out;
}

}  // namespace infosched::config
