#pragma once
// `infosched plugins new KIND NAME [DIR]`: the files of a new plugin project
// (source, conformance test, CMakeLists.txt) that build against the installed
// package and pass `infosched plugins check` as written.

#include <string>
#include <vector>

namespace infosched::cli {

struct TemplateFile {
  std::string path;  // relative to the project folder
  std::string text;
};

// `kind` is sensor, reward or search; `name` the plugin's name (lower case,
// digits and underscores, starting with a letter). Throws ParameterError on
// an unknown kind or a bad name.
std::vector<TemplateFile> plugin_template(const std::string& kind, const std::string& name);

}  // namespace infosched::cli
