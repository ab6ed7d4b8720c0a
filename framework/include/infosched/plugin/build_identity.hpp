#pragma once
// What a run's records were computed by, beyond the versions the plugins
// declare: the bytes of the core library and of each plugin library. A
// declared version can stay while the code behind it changes; the bytes
// cannot, so `--resume` refuses the records of another build.

#include <filesystem>
#include <string>

namespace infosched {

// The FNV-1a digest of a file's bytes, 16 hex digits. Throws Error if the
// file cannot be read.
std::string file_digest(const std::filesystem::path& file);

// The core library's own file (the one this process loaded).
std::filesystem::path core_library_file();

}  // namespace infosched
