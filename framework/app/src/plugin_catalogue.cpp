#include "infosched/app/plugin_catalogue.hpp"

#include "infosched/app/loaded_experiment.hpp"

namespace infosched::app {

namespace {

nlohmann::json value_json(const ParameterValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

}  // namespace

nlohmann::json plugin_json(const PluginInfo& p) {
  const auto& d = *p.descriptor;
  nlohmann::json params = nlohmann::json::array();
  for (const auto& s : d.parameters) {
    nlohmann::json j{{"name", s.name},       {"type", to_string(s.type)},
                     {"required", s.required()}, {"unit", s.unit},
                     {"doc", s.doc},         {"allowed", s.allowed()}};
    if (s.default_value) j["default"] = value_json(*s.default_value);
    if (s.min) j[s.min_exclusive ? "exclusive_min" : "min"] = *s.min;
    if (s.max) j[s.max_exclusive ? "exclusive_max" : "max"] = *s.max;
    if (!s.choices.empty()) j["choices"] = s.choices;
    params.push_back(j);
  }
  return {{"kind", to_string(d.kind)},       {"name", d.name},
          {"version", d.version},            {"description", d.description},
          {"library", p.library->path().string()}, {"optimised", p.library->optimised()},
          {"parameters", params}};
}

nlohmann::json plugins_json() {
  PluginRegistry registry = default_registry();
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : registry.plugins()) out.push_back(plugin_json(p));
  return out;
}

}  // namespace infosched::app
