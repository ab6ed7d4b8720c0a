#include "infosched/errors.hpp"

namespace infosched {

Error::Error(const std::string& message) : std::runtime_error(message) {}
Error::~Error() = default;

std::string SourceLocation::to_string() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

static std::string config_message(const SourceLocation& where, const std::string& problem) {
  std::string s = where.to_string() + ": ";
  if (!where.key_path.empty()) s += where.key_path + ": ";
  return s + problem;
}

ConfigError::ConfigError(SourceLocation where, const std::string& problem)
    : Error(config_message(where, problem)), where_(std::move(where)), problem_(problem) {}
ConfigError::~ConfigError() = default;

PluginError::PluginError(std::filesystem::path library, const std::string& problem)
    : Error(library.empty() ? problem : "plugin library '" + library.string() + "': " + problem),
      library_(std::move(library)) {}
PluginError::~PluginError() = default;
LibraryLoadError::~LibraryLoadError() = default;
ManifestError::~ManifestError() = default;
AbiMismatchError::~AbiMismatchError() = default;
UnknownPluginError::~UnknownPluginError() = default;
PluginFactoryError::~PluginFactoryError() = default;
ParameterError::~ParameterError() = default;
UndeclaredParameterError::~UndeclaredParameterError() = default;
NumericalError::~NumericalError() = default;
NotPositiveDefiniteError::~NotPositiveDefiniteError() = default;
DegenerateGeometryError::~DegenerateGeometryError() = default;
TrackInitiationError::~TrackInitiationError() = default;

}  // namespace infosched
