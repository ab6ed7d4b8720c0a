// A manifest from a (pretend) future framework: ABI version 999.
#include "infosched/plugin/manifest.hpp"

static std::vector<infosched::PluginDescriptor> no_plugins() { return {}; }

static const infosched::ManifestHeader* future_manifest() {
  static const infosched::ManifestHeader header{infosched::kManifestMagic, 999u,
                                                INFOSCHED_COMPILER_TAG, "9.9.9", &no_plugins, 1u};
  return &header;
}
BOOST_DLL_ALIAS(future_manifest, infosched_plugins)
