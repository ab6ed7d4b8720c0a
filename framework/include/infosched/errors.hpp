#pragma once
// The error types of infosched. Every error a user can cause (a bad config, a
// bad plugin, a bad input file) is one of these, with a message that names the
// file/line/key or the library and says what is allowed. Programmer errors may
// assert instead.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace infosched {

// Base of every infosched error.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message);
  ~Error() override;
};

// Where in a config file a problem sits. line and column are 1-based; 0 means
// unknown (for example a missing file).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key_path;  // e.g. platforms[1].sensors[0].params.sigma_deg

  // "file:line:col" (or just "file" when the position is unknown).
  std::string to_string() const;
};

// A config or input file is unreadable, malformed or violates the schema.
// what() reads "file:line:col: key_path: problem".
class ConfigError : public Error {
 public:
  ConfigError(SourceLocation where, const std::string& problem);
  ~ConfigError() override;
  const SourceLocation& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  SourceLocation where_;
  std::string problem_;
};

// A plugin library or plugin could not be used. what() names the library.
class PluginError : public Error {
 public:
  PluginError(std::filesystem::path library, const std::string& problem);
  ~PluginError() override;
  const std::filesystem::path& library() const { return library_; }

 private:
  std::filesystem::path library_;
};

// The file is missing or is not a loadable shared library.
class LibraryLoadError : public PluginError {
 public:
  using PluginError::PluginError;
  ~LibraryLoadError() override;
};

// The library has no manifest alias, or its manifest is malformed (for example
// two plugins with one name, or a plugin whose kind and factory disagree).
class ManifestError : public PluginError {
 public:
  using PluginError::PluginError;
  ~ManifestError() override;
};

// The library was built against a different plugin ABI or compiler.
class AbiMismatchError : public PluginError {
 public:
  using PluginError::PluginError;
  ~AbiMismatchError() override;
};

// No plugin of that kind and name is known.
class UnknownPluginError : public PluginError {
 public:
  using PluginError::PluginError;
  ~UnknownPluginError() override;
};

// A plugin's factory threw while creating an object; carries its message.
class PluginFactoryError : public PluginError {
 public:
  using PluginError::PluginError;
  ~PluginFactoryError() override;
};

// Parameters given programmatically (not from a config file) violate a schema.
class ParameterError : public Error {
 public:
  using Error::Error;
  ~ParameterError() override;
};

// A plugin read a parameter that is not in the set it was given, which after
// validation holds exactly the parameters it declares: a defect of the
// plugin, not of the user's config.
class UndeclaredParameterError : public ParameterError {
 public:
  using ParameterError::ParameterError;
  ~UndeclaredParameterError() override;
};

// Numerical trouble caught where it starts: NaN input, a covariance that is not
// positive definite, a degenerate measurement geometry.
class NumericalError : public Error {
 public:
  using Error::Error;
  ~NumericalError() override;
};

// A covariance or information matrix that must be symmetric positive definite
// is not.
class NotPositiveDefiniteError : public NumericalError {
 public:
  using NumericalError::NumericalError;
  ~NotPositiveDefiniteError() override;
};

// A measurement is undefined for the geometry at hand: a bearing from the
// sensor's own position, a target on a TDOA baseline extension, NaN inputs.
class DegenerateGeometryError : public NumericalError {
 public:
  using NumericalError::NumericalError;
  ~DegenerateGeometryError() override;
};

// A sensor was asked to start a track and cannot: it does not initiate
// tracks (SensorModel::initiates_tracks() is false). A DegenerateGeometryError,
// so every caller that skips a measurement which cannot start a target skips
// this one too.
class TrackInitiationError : public DegenerateGeometryError {
 public:
  using DegenerateGeometryError::DegenerateGeometryError;
  ~TrackInitiationError() override;
};

}  // namespace infosched
