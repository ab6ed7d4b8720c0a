#pragma once
// Results are written to a temporary name in the same directory and renamed
// into place, so an interrupted run leaves only whole files.

#include <filesystem>
#include <fstream>
#include <string>

namespace infosched {

// Writes `content` to `path` atomically (creating parent directories). Throws
// Error naming the file if it cannot be written.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// A file written a piece at a time (rows as realisations finish) under a
// temporary name, and renamed into place by commit(). Destroyed without
// commit() (an error, an interrupted run) it removes the temporary file.
class AtomicFileStream {
 public:
  explicit AtomicFileStream(std::filesystem::path path);  // throws Error naming the file
  ~AtomicFileStream();
  AtomicFileStream(const AtomicFileStream&) = delete;
  AtomicFileStream& operator=(const AtomicFileStream&) = delete;

  void write(const std::string& text);  // throws Error if the write fails
  void commit();

 private:
  std::filesystem::path path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace infosched
