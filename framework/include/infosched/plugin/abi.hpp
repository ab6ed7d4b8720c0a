#pragma once
// The plugin ABI: what a plugin library and the framework must agree on before
// any C++ object crosses between them. The loader reads these from a plain C
// header of the manifest first, and refuses the library on any mismatch.

#include <cstdint>

// Bump on any change to an interface header, the manifest or ParameterSet
// (the test abi.fingerprint_matches_version enforces it:
// tests/abi/abi_fingerprint.py).
#define INFOSCHED_PLUGIN_ABI_VERSION 16

#define INFOSCHED_DETAIL_STR2(x) #x
#define INFOSCHED_DETAIL_STR(x) INFOSCHED_DETAIL_STR2(x)

// C++ types (std::string, std::function, vtables) cross the plugin boundary, so
// the plugin must come from a compatible compiler and standard library.
#if defined(__clang__)
#define INFOSCHED_DETAIL_COMPILER "clang-" INFOSCHED_DETAIL_STR(__clang_major__)
#elif defined(__GNUC__)
#define INFOSCHED_DETAIL_COMPILER "gcc-" INFOSCHED_DETAIL_STR(__GNUC__)
#else
#define INFOSCHED_DETAIL_COMPILER "unknown"
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI)
#define INFOSCHED_DETAIL_STDLIB "libstdc++-cxx11abi" INFOSCHED_DETAIL_STR(_GLIBCXX_USE_CXX11_ABI)
#elif defined(_LIBCPP_VERSION)
#define INFOSCHED_DETAIL_STDLIB "libc++"
#else
#define INFOSCHED_DETAIL_STDLIB "unknown-stdlib"
#endif
#define INFOSCHED_COMPILER_TAG INFOSCHED_DETAIL_COMPILER "/" INFOSCHED_DETAIL_STDLIB

namespace infosched {

inline constexpr std::uint32_t kPluginAbiVersion = INFOSCHED_PLUGIN_ABI_VERSION;
inline constexpr std::uint32_t kManifestMagic = 0x49534348u;  // "ISCH"

// The ABI version and compiler tag of the core library actually loaded (the
// ones a plugin is checked against).
std::uint32_t framework_abi_version();
const char* framework_compiler_tag();

}  // namespace infosched
