// `infosched plugins list|describe|check`.

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "commands.hpp"
#include "infosched/app/plugin_catalogue.hpp"
#include "infosched/app/plugin_templates.hpp"
#include "infosched/conformance/plugin_checks.hpp"
#include "infosched/errors.hpp"
#include "infosched/plugin/abi.hpp"
#include "infosched/plugin/plugin_registry.hpp"
#include "infosched/util/suggest.hpp"

namespace infosched::cli {

namespace {

// An -O0 plugin gives the same results many times slower; nothing else
// would tell its author.
std::string unoptimised_warning(const PluginLibrary& lib) {
  return "warning: " + lib.path().string() +
         " was compiled without optimisation; it gives the same results many times slower "
         "(configure its build with -DCMAKE_BUILD_TYPE=Release)";
}

int list(bool json) {
  if (json) {
    std::cout << app::plugins_json().dump(2) << "\n";
    return 0;
  }
  PluginRegistry registry = app::default_registry();
  const auto plugins = registry.plugins();
  if (plugins.empty()) std::cout << "no plugins found\n";
  std::set<const PluginLibrary*> warned;
  for (const auto& p : plugins) {
    if (!p.library->optimised() && warned.insert(p.library.get()).second) {
      std::cerr << unoptimised_warning(*p.library) << "\n";
    }
  }
  for (const auto& p : plugins) {
    std::cout << std::left << std::setw(8) << to_string(p.descriptor->kind) << std::setw(16)
              << p.descriptor->name << std::setw(9) << p.descriptor->version
              << p.descriptor->description << "\n";
  }
  return 0;
}

void print_schema(const PluginDescriptor& d, const std::string& library) {
  std::cout << d.name << " (" << to_string(d.kind) << " plugin, version " << d.version << ")\n"
            << "  " << d.description << "\n  library: " << library << "\n";
  if (d.parameters.empty()) {
    std::cout << "  parameters: none\n";
    return;
  }
  std::cout << "  parameters:\n";
  for (const auto& s : d.parameters) {
    std::cout << "    " << s.name << ": " << s.allowed();
    if (s.default_value) {
      std::cout << ", default " << format_value(*s.default_value);
    } else {
      std::cout << ", required";
    }
    std::cout << "\n      " << s.doc << "\n";
  }
}

int describe(const std::string& name, const std::string& kind_name, bool json) {
  PluginRegistry registry = app::default_registry();
  std::vector<PluginInfo> matches;
  std::vector<std::string> names;
  for (const auto& p : registry.plugins()) {
    const bool kind_ok = kind_name.empty() || to_string(p.descriptor->kind) == kind_name;
    if (kind_ok && p.descriptor->name == name) matches.push_back(p);
    if (kind_ok) names.push_back(p.descriptor->name);
  }
  if (matches.empty()) {
    const std::string hint = closest_match(name, names);
    throw UnknownPluginError({}, "no plugin named '" + name + "'" +
                                     (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                                     "; known plugins: " + join(names));
  }
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& p : matches) out.push_back(app::plugin_json(p));
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  for (const auto& p : matches) print_schema(*p.descriptor, p.library->path().string());
  return 0;
}

// `--param [plugin.]key=value`: for every plugin of the library that declares
// `key` (or only the one named), the value read as the declared type.
std::map<std::string, std::map<std::string, ParameterValue>> given_parameters(
    const PluginRegistry& registry, const std::vector<std::string>& params) {
  std::map<std::string, std::map<std::string, ParameterValue>> out;
  for (const std::string& item : params) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ParameterError("--param '" + item + "': expected key=value or plugin.key=value");
    }
    std::string key = item.substr(0, eq), plugin;
    const std::string text = item.substr(eq + 1);
    if (const std::size_t dot = key.find('.'); dot != std::string::npos) {
      plugin = key.substr(0, dot);
      key = key.substr(dot + 1);
    }
    std::vector<std::string> declared;
    bool used = false;
    for (const auto& p : registry.plugins()) {
      if (!plugin.empty() && p.descriptor->name != plugin) continue;
      for (const auto& spec : p.descriptor->parameters) declared.push_back(p.descriptor->name + "." + spec.name);
      if (const ParameterSpec* spec = find_parameter(p.descriptor->parameters, key)) {
        out[p.descriptor->name][key] = parse_value(*spec, text);
        used = true;
      }
    }
    if (!used) {
      throw ParameterError("--param '" + item + "': no plugin in the library declares '" +
                           (plugin.empty() ? key : plugin + "." + key) + "'; declared: " +
                           (declared.empty() ? std::string("none") : join(declared)));
    }
  }
  return out;
}

int check(const std::string& library, const std::vector<std::string>& params) {
  // Only the library under test: a clean registry, so its names cannot clash
  // with the built-ins.
  PluginRegistry registry;
  const auto lib = registry.add_library(library);
  std::cout << "library " << lib->path().string() << ": manifest OK (ABI "
            << framework_abi_version() << ", built against infosched " << lib->framework_version()
            << "), " << lib->plugins().size() << " plugin(s)\n";
  if (!lib->optimised()) std::cout << "  WARN  " << unoptimised_warning(*lib) << "\n";
  const auto given = given_parameters(registry, params);
  bool ok = true;
  for (const auto& p : registry.plugins()) {
    std::cout << to_string(p.descriptor->kind) << " plugin '" << p.descriptor->name << "':\n";
    const auto it = given.find(p.descriptor->name);
    for (const auto& r : conformance::check_plugin(p, it == given.end() ? decltype(it->second){} : it->second)) {
      const char* status = r.skipped ? "SKIP" : (r.passed ? "PASS" : "FAIL");
      std::cout << "  " << status << "  " << r.name;
      if (!r.detail.empty()) std::cout << ": " << r.detail;
      std::cout << "\n";
      ok = ok && r.passed;
    }
  }
  std::cout << (ok ? "all checks passed\n" : "some checks FAILED\n");
  return ok ? 0 : 1;
}

int new_plugin(const std::string& kind, const std::string& name, const std::string& dir, int dimension) {
  const std::filesystem::path folder = dir.empty() ? std::filesystem::path(name) : std::filesystem::path(dir);
  const auto files = app::write_plugin_project(kind, name, folder, dimension);
  std::cout << "wrote " << kind << " plugin '" << name << "' in " << folder.string() << ":";
  for (const auto& f : files) std::cout << " " << f.path;
  std::cout << "\nbuild and check it against the installed infosched:\n"
            << "  cmake -S " << folder.string() << " -B " << (folder / "build").string()
            << " -DCMAKE_PREFIX_PATH=<infosched prefix>\n"
            << "  cmake --build " << (folder / "build").string() << " && ctest --test-dir "
            << (folder / "build").string() << "\n";
  return 0;
}

}  // namespace

void add_plugin_commands(CLI::App& app, Command& selected) {
  auto* plugins = app.add_subcommand("plugins", "list, describe and check plugins");
  plugins->require_subcommand(1);

  auto* list_cmd = plugins->add_subcommand("list", "list every plugin found on the plugin path");
  auto json_list = std::make_shared<bool>(false);
  list_cmd->add_flag("--json", *json_list, "print as JSON, with the parameter schemas");
  list_cmd->callback([&selected, json_list] { selected = [json_list] { return list(*json_list); }; });

  auto* describe_cmd = plugins->add_subcommand("describe", "print a plugin's parameter schema");
  auto name = std::make_shared<std::string>();
  auto kind = std::make_shared<std::string>();
  auto json_describe = std::make_shared<bool>(false);
  describe_cmd->add_option("NAME", *name, "plugin name")->required();
  describe_cmd->add_option("--kind", *kind, "only plugins of this kind")
      ->check(CLI::IsMember({"sensor", "reward", "search"}));
  describe_cmd->add_flag("--json", *json_describe, "print as JSON");
  describe_cmd->callback([&selected, name, kind, json_describe] {
    selected = [name, kind, json_describe] { return describe(*name, *kind, *json_describe); };
  });

  auto* check_cmd = plugins->add_subcommand(
      "check", "load a plugin library, validate its manifest and run the conformance checks");
  auto library = std::make_shared<std::string>();
  auto* new_cmd = plugins->add_subcommand(
      "new", "write a plugin project (source, conformance test, CMakeLists.txt) that passes plugins check");
  auto new_kind = std::make_shared<std::string>();
  auto new_name = std::make_shared<std::string>();
  auto new_dir = std::make_shared<std::string>();
  new_cmd->add_option("KIND", *new_kind, "sensor, reward or search")
      ->required()
      ->check(CLI::IsMember({"sensor", "reward", "search"}));
  new_cmd->add_option("NAME", *new_name, "the plugin's name (lower case, digits, underscores)")->required();
  new_cmd->add_option("DIR", *new_dir, "folder to write (default: NAME); must not hold the files yet");
  auto new_dimension = std::make_shared<int>(1);
  new_cmd->add_option("--dimension", *new_dimension,
                      "a sensor's measurement dimension: 1, a bearing (default); 2, bearing and range");
  new_cmd->callback([&selected, new_kind, new_name, new_dir, new_dimension] {
    selected = [new_kind, new_name, new_dir, new_dimension] {
      return new_plugin(*new_kind, *new_name, *new_dir, *new_dimension);
    };
  });

  auto params = std::make_shared<std::vector<std::string>>();
  check_cmd->add_option("LIBRARY", *library, "path of the plugin library (.so)")->required();
  check_cmd->add_option("--param", *params,
                        "check with this value instead of the default: key=value (every plugin that declares "
                        "key) or plugin.key=value; repeatable");
  check_cmd->callback([&selected, library, params] {
    selected = [library, params] { return check(*library, *params); };
  });
}

}  // namespace infosched::cli
