#include "infosched/config/config_override.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <regex>

#include "infosched/errors.hpp"
#include "infosched/util/suggest.hpp"

namespace infosched {

namespace {

struct Segment {
  std::string key;
  bool selects = false;  // key[selector]
  std::string selector;
};

std::vector<Segment> parse_path(const std::string& path) {
  static const std::regex segment(R"(([A-Za-z_][A-Za-z0-9_]*)(\[([^\]]+)\])?)");
  std::vector<Segment> out;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    std::smatch m;
    if (!std::regex_match(part, m, segment)) {
      throw ParameterError("--set " + path + ": '" + part + "' is not a key or key[name] / key[index]");
    }
    out.push_back({m[1], m[2].matched, m[3]});
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return out;
}

std::string keys_of(const YAML::Node& map) {
  std::vector<std::string> keys;
  for (const auto& kv : map) keys.push_back(kv.first.as<std::string>());
  return keys.empty() ? std::string("none") : join(keys);
}

// The list element `selector` names: an index, or the element whose `name` is it.
YAML::Node element(const YAML::Node& list, const std::string& selector, const std::string& where) {
  if (!list.IsSequence()) throw ParameterError(where + " is not a list");
  if (std::regex_match(selector, std::regex("[0-9]+"))) {
    const std::size_t i = std::stoul(selector);
    if (i >= list.size()) {
      throw ParameterError(where + " has " + std::to_string(list.size()) + " elements; no index " + selector);
    }
    return list[i];
  }
  std::vector<std::string> names;
  for (const auto& e : list) {
    if (e.IsMap() && e["name"] && e["name"].IsScalar()) {
      if (e["name"].as<std::string>() == selector) return e;
      names.push_back(e["name"].as<std::string>());
    }
  }
  const std::string hint = closest_match(selector, names);
  throw ParameterError(where + " has no element named '" + selector + "'" +
                       (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                       "; names: " + (names.empty() ? std::string("none") : join(names)));
}

void apply(YAML::Node& root, const ConfigOverride& o) {
  const std::vector<Segment> path = parse_path(o.path);
  const std::string prefix = "--set " + o.path + ": ";
  YAML::Node node = root;
  std::string where = "the config";
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Segment& s = path[i];
    const bool last = i + 1 == path.size();
    if (!node.IsMap()) throw ParameterError(prefix + where + " is not a mapping");
    const std::string here = where == "the config" ? s.key : where + "." + s.key;
    if (!node[s.key]) {
      if (last && !s.selects) {
        // A key the mapping lacks (a parameter at its default): added.
        node[s.key] = YAML::Load(o.value);
        return;
      }
      if (!s.selects) {
        // A section the config leaves at its defaults (a plugin's params, a
        // tracker option group): added. Whether the key exists at all is the
        // strict reader's to say, with what is allowed there.
        node[s.key] = YAML::Node(YAML::NodeType::Map);
      }
    }
    if (!node[s.key]) {
      const std::string hint = [&] {
        std::vector<std::string> keys;
        for (const auto& kv : node) keys.push_back(kv.first.as<std::string>());
        return closest_match(s.key, keys);
      }();
      throw ParameterError(prefix + where + " has no key '" + s.key + "'" +
                           (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + "; keys: " + keys_of(node));
    }
    // reset() rebinds a handle; operator= would write into the tree.
    YAML::Node next;
    next.reset(node[s.key]);
    if (s.selects) {
      try {
        next.reset(element(next, s.selector, here));
      } catch (const ParameterError& e) {
        throw ParameterError(prefix + e.what());
      }
    }
    if (last) {
      if (next.IsMap() || (next.IsSequence() && !s.selects && o.value.rfind('[', 0) != 0)) {
        throw ParameterError(prefix + here + " is a " + (next.IsMap() ? "mapping" : "list") +
                             ", not a value; give a path to one of its values");
      }
      next = YAML::Load(o.value);
      return;
    }
    node.reset(next);
    where = here + (s.selects ? "[" + s.selector + "]" : "");
  }
}

// A relative path scalar made absolute against `base`.
void absolutise(YAML::Node node, const std::filesystem::path& base) {
  if (!node || !node.IsScalar()) return;
  const std::filesystem::path p = node.as<std::string>();
  if (p.is_relative()) node = (base / p).lexically_normal().string();
}

// A plugin reference that names a library file rather than a plugin.
bool is_library_path(const YAML::Node& node) {
  if (!node || !node.IsScalar()) return false;
  const std::string s = node.as<std::string>();
  return s.find('/') != std::string::npos || s.ends_with(".so");
}

void absolutise_paths(YAML::Node& root, const std::filesystem::path& base) {
  if (root["plugin_paths"] && root["plugin_paths"].IsSequence()) {
    for (auto item : root["plugin_paths"]) absolutise(item, base);
  }
  if (root["scenario"] && root["scenario"]["targets"] && root["scenario"]["targets"].IsSequence()) {
    for (auto t : root["scenario"]["targets"]) {
      if (t.IsMap() && t["trajectory_file"]) absolutise(t["trajectory_file"], base);
    }
  }
  const auto plugin_of = [&](YAML::Node holder) {
    if (holder && holder.IsMap() && is_library_path(holder["plugin"])) absolutise(holder["plugin"], base);
  };
  if (root["platforms"] && root["platforms"].IsSequence()) {
    for (auto platform : root["platforms"]) {
      if (platform.IsMap() && platform["sensors"] && platform["sensors"].IsSequence()) {
        for (auto sensor : platform["sensors"]) plugin_of(sensor);
      }
    }
  }
  if (root["policies"] && root["policies"].IsSequence()) {
    for (auto policy : root["policies"]) {
      if (!policy.IsMap()) continue;
      plugin_of(policy["reward"]);
      plugin_of(policy["search"]);
    }
  }
}

}  // namespace

std::pair<std::string, std::vector<std::string>> parse_sweep_option(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw ParameterError("--set '" + text + "': expected key.path=value[,value...]");
  }
  std::vector<std::string> values;
  std::string current;
  int depth = 0;
  for (char c : text.substr(eq + 1)) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      values.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  values.push_back(current);
  for (const auto& v : values) {
    if (v.find_first_not_of(' ') == std::string::npos) {
      throw ParameterError("--set '" + text + "': an empty value");
    }
  }
  return {text.substr(0, eq), values};
}

std::string apply_overrides(const std::string& yaml, const std::string& name,
                            const std::vector<ConfigOverride>& overrides, const std::string& base_directory) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ParameterError(name + ": invalid YAML: " + e.msg);
  }
  for (const auto& o : overrides) {
    try {
      YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      throw ParameterError("--set " + o.path + "=" + o.value + ": not a YAML value: " + e.msg);
    }
    apply(root, o);
  }
  if (!base_directory.empty() && root.IsMap()) absolutise_paths(root, std::filesystem::absolute(base_directory));
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

std::vector<std::vector<ConfigOverride>> sweep_points(
    const std::vector<std::pair<std::string, std::vector<std::string>>>& options) {
  std::vector<std::vector<ConfigOverride>> points{{}};
  for (const auto& [path, values] : options) {
    std::vector<std::vector<ConfigOverride>> next;
    for (const auto& point : points) {
      for (const auto& v : values) {
        auto p = point;
        p.push_back({path, v});
        next.push_back(std::move(p));
      }
    }
    points = std::move(next);
  }
  return points;
}

}  // namespace infosched
