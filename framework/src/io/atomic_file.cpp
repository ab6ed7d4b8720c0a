#include "infosched/io/atomic_file.hpp"

#include <fstream>
#include <system_error>

#include "infosched/errors.hpp"

namespace infosched {

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) throw Error("cannot create directory " + path.parent_path().string() + ": " + ec.message());
  const auto temporary = std::filesystem::path(path.string() + ".partial");
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot write " + temporary.string());
    out << content;
    out.flush();
    if (!out) throw Error("writing " + temporary.string() + " failed");
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw Error("cannot rename " + temporary.string() + " to " + path.string() + ": " + ec.message());
}

}  // namespace infosched
