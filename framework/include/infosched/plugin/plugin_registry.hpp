#pragma once
// The plugins known to one run: loaded from the built-in plugin directory,
// then INFOSCHED_PLUGIN_PATH (':'-separated), then paths a config names. A
// reference is a plugin name ("aoa") or "file.so:name" for a plugin from one
// particular library.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "infosched/plugin/plugin_descriptor.hpp"
#include "infosched/plugin/plugin_library.hpp"

namespace infosched {

class SensorModel;
class Reward;
class ActionSearch;

struct PluginInfo {
  const PluginDescriptor* descriptor = nullptr;
  std::shared_ptr<const PluginLibrary> library;
};

class PluginRegistry {
 public:
  PluginRegistry() = default;

  // A registry with the built-in directory and INFOSCHED_PLUGIN_PATH loaded.
  // Libraries that fail to load there are recorded in load_problems().
  static PluginRegistry with_default_paths();

  // The directory of the built-in plugins, found next to the core library.
  static std::filesystem::path builtin_directory();

  // Loads every shared library in `directory` (not recursive). A library that
  // fails to load is recorded in load_problems(), not thrown, so one broken
  // file on a search path does not hide the others. Missing directories are
  // ignored.
  void add_directory(const std::filesystem::path& directory);

  // Loads one library and registers its plugins. Throws the PluginLibrary::load
  // errors, and ManifestError if a plugin name of the same kind is already
  // registered from another library (naming both). Loading the same file twice
  // is a no-op. Returns the library.
  std::shared_ptr<const PluginLibrary> add_library(const std::filesystem::path& file);

  // The plugin of `kind` for `reference` ("name" or "path/lib.so:name"; a
  // relative path is taken from `base_directory`). Throws UnknownPluginError
  // with a "did you mean" and the list of known names, or the load errors.
  PluginInfo resolve(PluginKind kind, std::string_view reference,
                     const std::filesystem::path& base_directory = {});

  // Every registered plugin, sorted by kind then name.
  std::vector<PluginInfo> plugins() const;

  // Messages of libraries on the search paths that failed to load.
  const std::vector<std::string>& load_problems() const { return load_problems_; }

  // Create an object from a resolved plugin with validated parameters. The
  // object keeps the library loaded. Throws PluginFactoryError if the factory
  // throws or returns null.
  static std::shared_ptr<SensorModel> create_sensor(const PluginInfo& plugin,
                                                    const ParameterSet& parameters);
  static std::shared_ptr<Reward> create_reward(const PluginInfo& plugin,
                                               const ParameterSet& parameters);
  static std::shared_ptr<ActionSearch> create_search(const PluginInfo& plugin,
                                                     const ParameterSet& parameters);

 private:
  std::vector<std::shared_ptr<const PluginLibrary>> libraries_;
  std::vector<PluginInfo> plugins_;
  std::vector<std::string> load_problems_;
};

}  // namespace infosched
