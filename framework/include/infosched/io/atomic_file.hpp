#pragma once
// Results are written to a temporary name in the same directory and renamed
// into place, so an interrupted run leaves only whole files.

#include <filesystem>
#include <string>

namespace infosched {

// Writes `content` to `path` atomically (creating parent directories). Throws
// Error naming the file if it cannot be written.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace infosched
