#include "infosched/io/atomic_file.hpp"

#include <fstream>
#include <system_error>

#include "infosched/errors.hpp"

namespace infosched {

namespace {
void create_parent(const std::filesystem::path& path) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) throw Error("cannot create directory " + path.parent_path().string() + ": " + ec.message());
}
}  // namespace

AtomicFileStream::AtomicFileStream(std::filesystem::path path)
    : path_(std::move(path)), temporary_(path_.string() + ".partial") {
  create_parent(path_);
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) throw Error("cannot write " + temporary_.string());
}

AtomicFileStream::~AtomicFileStream() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
}

void AtomicFileStream::write(const std::string& text) {
  out_ << text;
  if (!out_) throw Error("writing " + temporary_.string() + " failed");
}

void AtomicFileStream::commit() {
  out_.flush();
  if (!out_) throw Error("writing " + temporary_.string() + " failed");
  out_.close();
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) throw Error("cannot rename " + temporary_.string() + " to " + path_.string() + ": " + ec.message());
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  create_parent(path);
  std::error_code ec;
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
