#pragma once
// One loaded plugin library: its file, its checked manifest and the plugin
// descriptors it holds. Shared by every object created from it, so the code
// stays loaded while any of them lives.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "infosched/plugin/plugin_descriptor.hpp"

namespace infosched {

class PluginLibrary {
 public:
  // Loads `file` and validates its manifest. Throws LibraryLoadError (missing
  // file, not a shared library), ManifestError (no alias, bad or duplicate
  // entries, the manifest function threw) or AbiMismatchError.
  static std::shared_ptr<const PluginLibrary> load(const std::filesystem::path& file);

  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const std::filesystem::path& path() const { return path_; }
  const std::string& framework_version() const { return framework_version_; }
  // False for a library compiled without optimisation (ManifestHeader).
  bool optimised() const { return optimised_; }
  const std::vector<PluginDescriptor>& plugins() const { return plugins_; }

 private:
  struct Handle;
  PluginLibrary() = default;
  std::filesystem::path path_;
  std::string framework_version_;
  bool optimised_ = true;
  std::unique_ptr<Handle> handle_;  // declared before plugins_: destroyed after them
  std::vector<PluginDescriptor> plugins_;
};

}  // namespace infosched
