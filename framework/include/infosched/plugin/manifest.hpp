#pragma once
// What a plugin library exports: one Boost.DLL alias, `infosched_plugins`, to a
// function returning a plain C header (magic, ABI version, compiler tag) that
// the loader checks before it asks for the C++ list of plugin descriptors.
//
// A plugin library ends with one line:
//
//   INFOSCHED_PLUGIN_LIBRARY(my_plugins)
//
// where `std::vector<infosched::PluginDescriptor> my_plugins()` builds the
// list. No static initialisers run at load time: the list is built on request.

#include <boost/dll/alias.hpp>
#include <cstdint>
#include <vector>

#include "infosched/plugin/abi.hpp"
#include "infosched/plugin/plugin_descriptor.hpp"
#include "infosched/version.hpp"

namespace infosched {

using PluginListFunction = std::vector<PluginDescriptor> (*)();

// Layout fixed across ABI versions: only plain C types; fields are only ever
// appended (the loader reads a field only after checking the ABI version).
struct ManifestHeader {
  std::uint32_t magic;
  std::uint32_t abi_version;
  const char* compiler_tag;
  const char* framework_version;
  PluginListFunction plugins;  // called only after the checks above pass
  // 1 if the library was compiled with optimisation (__OPTIMIZE__), else 0:
  // an -O0 plugin gives the same results many times slower (20x in a
  // measured sensor plugin), and `plugins list` / `check` say so.
  std::uint32_t optimised;
};

#if defined(__OPTIMIZE__)
#define INFOSCHED_DETAIL_OPTIMISED 1u
#else
#define INFOSCHED_DETAIL_OPTIMISED 0u
#endif

using ManifestFunction = const ManifestHeader* ();

inline constexpr const char* kManifestAlias = "infosched_plugins";

}  // namespace infosched

#define INFOSCHED_PLUGIN_LIBRARY(plugin_list_function)                                  \
  static const ::infosched::ManifestHeader* infosched_manifest_entry() {                \
    static const ::infosched::ManifestHeader header{                                     \
        ::infosched::kManifestMagic, INFOSCHED_PLUGIN_ABI_VERSION, INFOSCHED_COMPILER_TAG, \
        INFOSCHED_VERSION_STRING, &plugin_list_function, INFOSCHED_DETAIL_OPTIMISED};    \
    return &header;                                                                      \
  }                                                                                      \
  BOOST_DLL_ALIAS(infosched_manifest_entry, infosched_plugins)
