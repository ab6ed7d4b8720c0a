#pragma once
// The framework's version, as compiled into the core library and as seen by the
// code that includes this header (a plugin records the latter in its manifest).

#include <string_view>

#define INFOSCHED_VERSION_STRING "0.1.0"

namespace infosched {

inline constexpr std::string_view kHeaderVersion = INFOSCHED_VERSION_STRING;

// The version of the core library actually loaded.
std::string_view library_version();

}  // namespace infosched
