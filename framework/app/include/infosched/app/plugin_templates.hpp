#pragma once
// `infosched plugins new KIND NAME [DIR]`: the files of a new plugin project
// (source, conformance test, CMakeLists.txt) that build against the installed
// package and pass `infosched plugins check` as written.

#include <filesystem>
#include <string>
#include <vector>

namespace infosched::app {

struct TemplateFile {
  std::string path;  // relative to the project folder
  std::string text;
};

// `kind` is sensor, reward or search; `name` the plugin's name (lower case,
// digits and underscores, starting with a letter); `dimension` a sensor's
// measurement dimension (1: a bearing; 2: bearing and range), 1 for the
// others. Throws ParameterError on an unknown kind, a bad name or dimension.
std::vector<TemplateFile> plugin_template(const std::string& kind, const std::string& name, int dimension = 1);

// plugin_template's files written under `folder` (created if need be), each
// atomically; returns them. Nothing is overwritten: if any file exists,
// ParameterError and nothing is written.
std::vector<TemplateFile> write_plugin_project(const std::string& kind, const std::string& name,
                                               const std::filesystem::path& folder, int dimension = 1);

}  // namespace infosched::app
