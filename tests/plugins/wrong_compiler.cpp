// A manifest that claims another compiler and standard library.
#include "infosched/plugin/manifest.hpp"

static std::vector<infosched::PluginDescriptor> no_plugins() { return {}; }

static const infosched::ManifestHeader* foreign_manifest() {
  static const infosched::ManifestHeader header{infosched::kManifestMagic,
                                                INFOSCHED_PLUGIN_ABI_VERSION, "msvc-19/msvcstl",
                                                INFOSCHED_VERSION_STRING, &no_plugins, 1u};
  return &header;
}
BOOST_DLL_ALIAS(foreign_manifest, infosched_plugins)
