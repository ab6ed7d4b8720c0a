#include "infosched/plugin/plugin_library.hpp"

#include <dlfcn.h>

#include <boost/dll/shared_library.hpp>
#include <cstring>
#include <fstream>
#include <set>

#include "infosched/errors.hpp"
#include "infosched/plugin/abi.hpp"
#include "infosched/plugin/manifest.hpp"

namespace infosched {

struct PluginLibrary::Handle {
  boost::dll::shared_library library;
};

PluginLibrary::~PluginLibrary() {
  // Descriptors hold std::function objects whose code lives in the library:
  // destroy them while it is still loaded.
  plugins_.clear();
}

namespace {

// Boost.DLL clears dlerror(), so ask the dynamic loader once more for its reason.
std::string dynamic_loader_reason(const std::filesystem::path& file) {
  void* h = ::dlopen(file.c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (h != nullptr) {
    ::dlclose(h);
    return "the dynamic loader refused it";
  }
  const char* reason = ::dlerror();
  return reason ? reason : "unknown reason";
}

bool has_elf_header(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in.gcount() == 4 && std::memcmp(magic, "\x7f" "ELF", 4) == 0;
}

void check_descriptors(const std::filesystem::path& file,
                       const std::vector<PluginDescriptor>& plugins) {
  std::set<std::pair<PluginKind, std::string>> seen;
  for (const auto& d : plugins) {
    const std::string label = std::string(to_string(d.kind)) + " plugin '" + d.name + "'";
    if (d.name.empty()) throw ManifestError(file, "a plugin has an empty name");
    if (d.name.find(':') != std::string::npos || d.name.find('/') != std::string::npos) {
      throw ManifestError(file, label + ": names may not contain ':' or '/'");
    }
    if (!seen.insert({d.kind, d.name}).second) {
      throw ManifestError(file, "two plugins share the name '" + d.name + "' (kind " +
                                    std::string(to_string(d.kind)) + ")");
    }
    const bool ok = (d.kind == PluginKind::kSensor && d.make_sensor && !d.make_reward &&
                     !d.make_search) ||
                    (d.kind == PluginKind::kReward && d.make_reward && !d.make_sensor &&
                     !d.make_search) ||
                    (d.kind == PluginKind::kSearch && d.make_search && !d.make_sensor &&
                     !d.make_reward);
    if (!ok) {
      throw ManifestError(file, label + ": exactly the factory matching its kind must be set");
    }
    std::set<std::string> names;
    for (const auto& p : d.parameters) {
      if (!names.insert(p.name).second) {
        throw ManifestError(file, label + " declares parameter '" + p.name + "' twice");
      }
      if (p.default_value) {
        const std::string problem = p.check(*p.default_value);
        if (!problem.empty()) {
          throw ManifestError(file, label + ": default of parameter '" + p.name + "' " + problem);
        }
      }
    }
  }
}

}  // namespace

std::shared_ptr<const PluginLibrary> PluginLibrary::load(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw LibraryLoadError(file, "file does not exist");
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw LibraryLoadError(file, "not a regular file");
  }
  if (!has_elf_header(file)) {
    throw LibraryLoadError(file, "not a shared library (no ELF header)");
  }

  std::shared_ptr<PluginLibrary> lib(new PluginLibrary());
  lib->path_ = std::filesystem::absolute(file).lexically_normal();
  lib->handle_ = std::make_unique<Handle>();
  boost::dll::fs::error_code load_error;
  lib->handle_->library.load(lib->path_.string(), boost::dll::load_mode::rtld_lazy |
                                                       boost::dll::load_mode::rtld_local,
                             load_error);
  if (load_error || !lib->handle_->library.is_loaded()) {
    throw LibraryLoadError(lib->path_,
                           "cannot be loaded as a shared library: " + dynamic_loader_reason(file));
  }
  if (!lib->handle_->library.has(kManifestAlias)) {
    throw ManifestError(lib->path_, std::string("no manifest: the library does not export the '") +
                                        kManifestAlias +
                                        "' alias (end the plugin source with "
                                        "INFOSCHED_PLUGIN_LIBRARY(...))");
  }

  const ManifestHeader* header = nullptr;
  try {
    auto& entry = lib->handle_->library.get_alias<ManifestFunction>(kManifestAlias);
    header = entry();
  } catch (const std::exception& e) {
    throw ManifestError(lib->path_, std::string("reading the manifest failed: ") + e.what());
  }
  if (header == nullptr || header->magic != kManifestMagic) {
    throw ManifestError(lib->path_, "the manifest alias does not point at an infosched manifest");
  }
  if (header->abi_version != framework_abi_version()) {
    throw AbiMismatchError(lib->path_,
                           "built against plugin ABI version " +
                               std::to_string(header->abi_version) +
                               ", but this framework uses ABI version " +
                               std::to_string(framework_abi_version()) +
                               "; rebuild the plugin against this infosched");
  }
  const std::string tag = header->compiler_tag ? header->compiler_tag : "";
  if (tag != framework_compiler_tag()) {
    throw AbiMismatchError(lib->path_, "built with compiler '" + tag +
                                           "', but this framework was built with '" +
                                           framework_compiler_tag() +
                                           "'; rebuild the plugin with the same toolchain");
  }
  lib->framework_version_ = header->framework_version ? header->framework_version : "";
  lib->optimised_ = header->optimised != 0;
  if (header->plugins == nullptr) throw ManifestError(lib->path_, "the manifest lists no plugins");
  try {
    lib->plugins_ = header->plugins();
  } catch (const std::exception& e) {
    throw ManifestError(lib->path_, std::string("building the plugin list threw: ") + e.what());
  } catch (...) {
    throw ManifestError(lib->path_, "building the plugin list threw a non-standard exception");
  }
  check_descriptors(lib->path_, lib->plugins_);
  // A plugin accepted stays mapped until the process exits (its objects still
  // share ownership of the library): its dependencies may keep state that
  // must not outlive their code, such as the flag registry gflags builds at
  // load time under Ceres (the horizon planner), which unloading would leave
  // behind as leaked memory and dangling registrations.
  if (::dlopen(lib->path_.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE) == nullptr) {
    throw LibraryLoadError(lib->path_, "could not be pinned in memory: " + dynamic_loader_reason(file));
  }
  return lib;
}

}  // namespace infosched
