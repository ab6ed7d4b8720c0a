#include "infosched/app/changed_config.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <system_error>

#include "infosched/errors.hpp"
#include "infosched/io/atomic_file.hpp"

namespace infosched::app {

PrivateConfigDir::PrivateConfigDir(int rank) {
  if (rank == 0) return;
  path_ = std::filesystem::temp_directory_path() /
          ("infosched-config-" + std::to_string(getpid()) + "-rank" + std::to_string(rank));
}

PrivateConfigDir::~PrivateConfigDir() {
  std::error_code ignored;
  if (!path_.empty()) std::filesystem::remove_all(path_, ignored);
}

std::filesystem::path PrivateConfigDir::folder(const std::filesystem::path& out, const std::string& sub) const {
  const std::filesystem::path base = path_.empty() ? out : path_;
  return sub.empty() ? base : base / sub;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(SourceLocation{path.string(), 0, 0, ""}, "cannot be read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path write_changed_config(const std::filesystem::path& config_file,
                                           const std::vector<ConfigOverride>& changes,
                                           const std::filesystem::path& folder, const std::string& header) {
  const std::filesystem::path file = folder / "config.yaml";
  std::error_code ec;
  if (std::filesystem::exists(file) && std::filesystem::equivalent(file, config_file, ec)) {
    throw ParameterError(file.string() + " is the config being changed; give another output directory");
  }
  const std::filesystem::path config_dir = config_file.parent_path();
  const std::string changed =
      apply_overrides(read_text(config_file), config_file.string(), changes, config_dir.empty() ? "." : config_dir.string());
  std::filesystem::create_directories(folder);
  write_file_atomically(file, header + changed);
  return file;
}

std::string config_to_read(const std::string& config_file, const std::vector<std::string>& sets,
                           const std::string& out, const PrivateConfigDir& private_dir, const std::string& command) {
  if (sets.empty()) return config_file;
  if (out.empty()) {
    throw ParameterError("--set changes the config: give --out for the results (the config's output_dir is for the "
                         "config as it is)");
  }
  std::vector<ConfigOverride> changes;
  std::string label;
  for (const auto& s : sets) {
    const auto [path, values] = parse_sweep_option(s);
    if (values.size() != 1) {
      throw ParameterError("--set '" + s + "': " + command + " takes one value (several are a sweep: infosched sweep)");
    }
    changes.push_back({path, values.front()});
    label += (label.empty() ? "" : ", ") + path + "=" + values.front();
  }
  const std::string header = "# " + config_file + " with --set " + label + "\n# (written by infosched " + command +
                             "; the same command reads it again)\n";
  return write_changed_config(config_file, changes, private_dir.folder(out), header).string();
}

}  // namespace infosched::app
