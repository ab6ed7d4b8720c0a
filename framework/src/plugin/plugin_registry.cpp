#include "infosched/plugin/plugin_registry.hpp"

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>

#include "infosched/errors.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/sensing/sensor_model.hpp"
#include "infosched/util/suggest.hpp"

namespace infosched {

namespace {

// Keeps the library loaded for as long as the object lives; the object is
// destroyed first (members are destroyed in reverse order).
template <typename T>
struct Holder {
  std::shared_ptr<const PluginLibrary> library;
  std::unique_ptr<T> object;
};

template <typename T, typename Factory>
std::shared_ptr<T> create(const PluginInfo& plugin, PluginKind kind, const Factory& factory,
                          const ParameterSet& parameters) {
  const auto& d = *plugin.descriptor;
  const auto& file = plugin.library->path();
  if (d.kind != kind) {
    throw UnknownPluginError(file, "plugin '" + d.name + "' is a " + std::string(to_string(d.kind)) +
                                       " plugin, not a " + std::string(to_string(kind)) +
                                       " plugin");
  }
  auto holder = std::make_shared<Holder<T>>();
  holder->library = plugin.library;
  try {
    holder->object = factory(parameters);
  } catch (const UndeclaredParameterError& e) {
    throw PluginFactoryError(file, std::string(to_string(kind)) + " plugin '" + d.name +
                                       "' has a defect: it " + e.what() +
                                       " (the config is not at fault; `infosched plugins check " +
                                       file.string() + "` shows this to the plugin's author)");
  } catch (const std::exception& e) {
    throw PluginFactoryError(file, std::string(to_string(kind)) + " plugin '" + d.name +
                                       "' refused to start: " + e.what());
  } catch (...) {
    throw PluginFactoryError(file, std::string(to_string(kind)) + " plugin '" + d.name +
                                       "' threw a non-standard exception");
  }
  if (!holder->object) {
    throw PluginFactoryError(file, "plugin '" + d.name + "' factory returned no object");
  }
  T* raw = holder->object.get();
  return std::shared_ptr<T>(std::move(holder), raw);
}

std::filesystem::path canonical_or_absolute(const std::filesystem::path& p) {
  std::error_code ec;
  auto c = std::filesystem::weakly_canonical(p, ec);
  return ec ? std::filesystem::absolute(p) : c;
}

}  // namespace

std::filesystem::path PluginRegistry::builtin_directory() {
  // The core library sits in <libdir>; the built-in plugins in
  // <libdir>/infosched/plugins, in the build tree and once installed.
  const auto self = boost::dll::this_line_location();
  return std::filesystem::path(self.parent_path().string()) / "infosched" / "plugins";
}

PluginRegistry PluginRegistry::with_default_paths() {
  PluginRegistry registry;
  registry.add_directory(builtin_directory());
  if (const char* env = std::getenv("INFOSCHED_PLUGIN_PATH")) {
    std::string paths = env;
    std::size_t start = 0;
    while (start <= paths.size()) {
      const std::size_t end = std::min(paths.find(':', start), paths.size());
      const std::string entry = paths.substr(start, end - start);
      if (!entry.empty()) {
        if (std::filesystem::is_directory(entry)) {
          registry.add_directory(entry);
        } else {
          try {
            registry.add_library(entry);
          } catch (const PluginError& e) {
            registry.load_problems_.push_back(e.what());
          }
        }
      }
      start = end + 1;
    }
  }
  return registry;
}

void PluginRegistry::add_directory(const std::filesystem::path& directory) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) return;
  const std::string suffix = boost::dll::shared_library::suffix().string();
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == suffix) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());  // deterministic order
  for (const auto& f : files) {
    try {
      add_library(f);
    } catch (const PluginError& e) {
      load_problems_.push_back(e.what());
    }
  }
}

std::shared_ptr<const PluginLibrary> PluginRegistry::add_library(
    const std::filesystem::path& file) {
  const auto path = canonical_or_absolute(file);
  for (const auto& lib : libraries_) {
    if (canonical_or_absolute(lib->path()) == path) return lib;
  }
  auto lib = PluginLibrary::load(path);
  for (const auto& d : lib->plugins()) {
    for (const auto& known : plugins_) {
      if (known.descriptor->kind == d.kind && known.descriptor->name == d.name) {
        throw ManifestError(lib->path(), "defines " + std::string(to_string(d.kind)) +
                                             " plugin '" + d.name +
                                             "', which is already defined by '" +
                                             known.library->path().string() +
                                             "'; plugin names must be unique per kind");
      }
    }
  }
  libraries_.push_back(lib);
  for (const auto& d : lib->plugins()) plugins_.push_back(PluginInfo{&d, lib});
  return lib;
}

PluginInfo PluginRegistry::resolve(PluginKind kind, std::string_view reference,
                                   const std::filesystem::path& base_directory) {
  const std::string ref(reference);
  const std::size_t colon = ref.rfind(':');
  if (colon != std::string::npos) {
    std::filesystem::path file = ref.substr(0, colon);
    const std::string name = ref.substr(colon + 1);
    if (file.is_relative() && !base_directory.empty()) file = base_directory / file;
    const auto lib = add_library(file);
    std::vector<std::string> names;
    for (const auto& d : lib->plugins()) {
      if (d.kind == kind && d.name == name) return PluginInfo{&d, lib};
      if (d.kind == kind) names.push_back(d.name);
    }
    const std::string hint = closest_match(name, names);
    throw UnknownPluginError(lib->path(),
                             "has no " + std::string(to_string(kind)) + " plugin '" + name + "'" +
                                 (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                                 "; it has: " + (names.empty() ? "none" : join(names)));
  }
  std::vector<std::string> names;
  for (const auto& p : plugins_) {
    if (p.descriptor->kind == kind && p.descriptor->name == ref) return p;
    if (p.descriptor->kind == kind) names.push_back(p.descriptor->name);
  }
  std::sort(names.begin(), names.end());
  const std::string hint = closest_match(ref, names);
  std::string message = "unknown " + std::string(to_string(kind)) + " plugin '" + ref + "'" +
                        (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                        "; known " + std::string(to_string(kind)) +
                        " plugins: " + (names.empty() ? "none" : join(names));
  if (!load_problems_.empty()) {
    message += "; " + std::to_string(load_problems_.size()) +
               " librar" + (load_problems_.size() == 1 ? "y" : "ies") +
               " on the plugin path failed to load: " + join(load_problems_, "; ");
  }
  throw UnknownPluginError({}, message);
}

std::vector<PluginInfo> PluginRegistry::plugins() const {
  auto out = plugins_;
  std::sort(out.begin(), out.end(), [](const PluginInfo& a, const PluginInfo& b) {
    if (a.descriptor->kind != b.descriptor->kind) return a.descriptor->kind < b.descriptor->kind;
    return a.descriptor->name < b.descriptor->name;
  });
  return out;
}

std::shared_ptr<SensorModel> PluginRegistry::create_sensor(const PluginInfo& plugin,
                                                           const ParameterSet& parameters) {
  return create<SensorModel>(plugin, PluginKind::kSensor, plugin.descriptor->make_sensor,
                             parameters);
}
std::shared_ptr<Reward> PluginRegistry::create_reward(const PluginInfo& plugin,
                                                      const ParameterSet& parameters) {
  return create<Reward>(plugin, PluginKind::kReward, plugin.descriptor->make_reward, parameters);
}
std::shared_ptr<ActionSearch> PluginRegistry::create_search(const PluginInfo& plugin,
                                                            const ParameterSet& parameters) {
  return create<ActionSearch>(plugin, PluginKind::kSearch, plugin.descriptor->make_search,
                              parameters);
}

}  // namespace infosched
