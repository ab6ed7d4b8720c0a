#pragma once
// A config with `--set` values applied, written next to the results it
// produces (`run --set`: OUT/config.yaml; `sweep`: OUT/point_NN/config.yaml),
// so a run can be read, repeated and resumed from the file it ran.

#include <filesystem>
#include <string>
#include <vector>

#include "infosched/config/config_override.hpp"

namespace infosched::app {

// Where a rank other than 0 of an MPI job keeps its copies of the changed
// configs (rank 0 writes them under OUT; the others must not write the same
// files): a directory of its own, removed when this object goes.
class PrivateConfigDir {
 public:
  explicit PrivateConfigDir(int rank);
  ~PrivateConfigDir();
  PrivateConfigDir(const PrivateConfigDir&) = delete;
  PrivateConfigDir& operator=(const PrivateConfigDir&) = delete;
  // The folder `sub` of OUT (rank 0) or of the private directory.
  std::filesystem::path folder(const std::filesystem::path& out, const std::string& sub = "") const;

 private:
  std::filesystem::path path_;
};

// The text of `path`; throws ConfigError naming it if it cannot be read.
std::string read_text(const std::filesystem::path& path);

// Writes FOLDER/config.yaml atomically: `config_file` with `changes` applied
// and its relative file paths made absolute (apply_overrides), under
// `header` (comment lines). Returns its path. Throws ParameterError for a
// change whose path breaks off, and if the file would be `config_file` itself.
std::filesystem::path write_changed_config(const std::filesystem::path& config_file,
                                           const std::vector<ConfigOverride>& changes,
                                           const std::filesystem::path& folder, const std::string& header);

// The config a command reads: `config_file` itself when `sets` is empty;
// else `config_file` with `sets` (key.path=value, one value each) applied,
// written by write_changed_config to OUT/config.yaml (`folder` is
// private_dir.folder(OUT)) under a header naming `command` and the changes.
// Throws ParameterError if `out` is empty or a --set has several values.
std::string config_to_read(const std::string& config_file, const std::vector<std::string>& sets,
                           const std::string& out, const PrivateConfigDir& private_dir, const std::string& command);

}  // namespace infosched::app
