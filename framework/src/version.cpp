#include "infosched/version.hpp"

#include "infosched/plugin/abi.hpp"

namespace infosched {

std::string_view library_version() { return INFOSCHED_VERSION_STRING; }
std::uint32_t framework_abi_version() { return kPluginAbiVersion; }
const char* framework_compiler_tag() { return INFOSCHED_COMPILER_TAG; }

}  // namespace infosched
