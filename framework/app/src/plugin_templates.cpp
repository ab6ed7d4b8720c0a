#include "infosched/app/plugin_templates.hpp"

#include <cctype>
#include <regex>

#include "guide_sensor.hpp"
#include "infosched/errors.hpp"
#include "infosched/io/atomic_file.hpp"

namespace infosched::app {

namespace {

// Placeholders: @NAME@ (the plugin name) and @CLASS@ (it in CamelCase).
// The sensors are the plugin guide's (guide_sensor.hpp), with their name and
// class replaced; these comments go first.
constexpr const char* kSensorIntro = R"TEMPLATE(// Sensor plugin `@NAME@`, from `infosched plugins new sensor`: a bearings
// receiver to start from (the one docs/writing-a-plugin.md walks through). A
// sensor writes measurement_space, measure, noise_covariance and
// birth_density; SensorModel's defaults give the rest (Jacobian by central
// differences, residual, sampling), and you override one when you can do better.
)TEMPLATE";
constexpr const char* kRangeBearingIntro = R"TEMPLATE(// Sensor plugin `@NAME@`, from `infosched plugins new sensor --dimension 2`:
// a bearing and range receiver to start from (docs/writing-a-plugin.md). A
// sensor writes measurement_space, measure, noise_covariance and
// birth_density; SensorModel's defaults give the rest (Jacobian by central
// differences, residual, sampling), and you override one when you can do better.
)TEMPLATE";

// A guide's sensor without its "extracted from" line, named @NAME@/@CLASS@.
std::string sensor_source(const std::string& intro, std::string text, const std::string& guide_class,
                          const std::string& guide_name) {
  text.erase(0, text.find('\n') + 1);
  for (const auto& [from, to] : {std::pair<std::string, std::string>{guide_class, "@CLASS@"}, {guide_name, "@NAME@"}}) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  }
  return intro + text;
}

constexpr const char* kReward = R"TEMPLATE(// Reward plugin `@NAME@`, from `infosched plugins new reward`: a closed-form
// expected divergence to start from. The core's closed-form reward does the
// linearisation, the detection probabilities and the sum over belief
// components; you give the divergence as a function of the information matrix
// Psi = R^-1/2 H P H' R^-1/2 (here the mutual information 1/2 log|I + Psi|),
// for a stacked measurement and for a scalar one.
#include <cmath>

#include "infosched/plugin/manifest.hpp"
#include "infosched/reward/closed_form.hpp"

namespace {
using namespace infosched;

std::unique_ptr<Reward> make_@NAME@(const ParameterSet& p) {
  return make_closed_form_reward({[](const StackedMatrix& psi) { return expected_kl(psi); },
                                  [](double psi) { return 0.5 * std::log1p(psi); }},
                                 closed_form_options(p));
}

std::vector<PluginDescriptor> plugins() {
  return {reward_plugin("@NAME@", "0.1.0", "an expected divergence (from the template)",
                        {reward_mode_parameter(), linearisation_parameter()}, make_@NAME@)};
}
}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
)TEMPLATE";

constexpr const char* kSearch = R"TEMPLATE(// Search plugin `@NAME@`, from `infosched plugins new search`: each platform
// in turn tries every one of its discrete actions with the others held, for
// `passes` rounds (exact in one pass for a separable reward). A search must
// return an action inside the space, and the same one for the same seed.
#include "infosched/plugin/manifest.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/search/coordinate_step.hpp"

namespace {
using namespace infosched;

// Declared once: the schema entry and the key the constructor reads it with.
const Parameter<std::int64_t> kPasses =
    Parameter<std::int64_t>("passes", "", "coordinate passes per decision").defaults_to(2).at_least(1).at_most(20);

class @CLASS@ final : public ActionSearch {
 public:
  // What it promises, declared once: it optimises (and, by the defaults, is
  // not exhaustive and keeps to the discrete velocities).
  explicit @CLASS@(const ParameterSet& p)
      : ActionSearch({.optimises = true}), passes_(static_cast<int>(p[kPasses])) {}

  SearchResult search(const Objective& objective, const ActionSpace& space,
                      std::span<const PlatformAction> previous, RandomGenerator&) const override {
    SearchResult r;
    r.action = starting_point(space, previous);
    for (int pass = 0; pass < passes_; ++pass) coordinate_pass(objective, space, r.action, r.evaluations);
    r.reward = objective.evaluate(r.action);
    ++r.evaluations;
    return r;
  }

 private:
  int passes_;
};

std::vector<PluginDescriptor> plugins() {
  return {search_plugin<@CLASS@>("@NAME@", "0.1.0", "coordinate passes over discrete actions (from the template)",
                                 {kPasses})};
}
}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
)TEMPLATE";

constexpr const char* kConformance = R"TEMPLATE(// The conformance suites for `@NAME@`, on the library this project builds.
#include "infosched/conformance/gtest/conformance_suites.hpp"

INFOSCHED_@KIND@_CONFORMANCE(@CLASS@, "@NAME@");
)TEMPLATE";

constexpr const char* kCMake = R"TEMPLATE(# Plugin `@NAME@`, from `infosched plugins new`. Build and test against the
# installed infosched:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<infosched prefix>
#   cmake --build build && ctest --test-dir build
#   infosched plugins check build/@NAME@.so
cmake_minimum_required(VERSION 3.25)
project(@NAME@ LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(infosched 0.1 CONFIG REQUIRED)

infosched_add_plugin(@NAME@ SOURCES @NAME@.cpp OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
infosched_add_plugin_test(@NAME@ SOURCES @NAME@_conformance_test.cpp)
)TEMPLATE";

// my_doppler -> MyDoppler.
std::string camel_case(const std::string& name) {
  std::string out;
  bool start_of_word = true;
  for (char c : name) {
    if (c == '_') {
      start_of_word = true;
      continue;
    }
    out += start_of_word ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    start_of_word = false;
  }
  return out;
}

std::string fill(std::string text, const std::string& name, const std::string& cls, const std::string& kind) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"@NAME@", name}, {"@CLASS@", cls}, {"@KIND@", kind}}) {
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
      text.replace(at, key.size(), value);
  }
  return text;
}

}  // namespace

std::vector<TemplateFile> plugin_template(const std::string& kind, const std::string& name, int dimension) {
  if (!std::regex_match(name, std::regex("[a-z][a-z0-9_]*"))) {
    throw ParameterError("plugin name '" + name +
                         "': use lower-case letters, digits and underscores, starting with a letter");
  }
  if (kind != "sensor" && kind != "reward" && kind != "search") {
    throw ParameterError("plugin kind '" + kind + "': expected sensor, reward or search");
  }
  if (dimension != 1 && (kind != "sensor" || dimension != 2)) {
    throw ParameterError("plugins new: --dimension " + std::to_string(dimension) +
                         (kind == "sensor" ? ": a sensor template has 1 or 2 dimensions" : ": only a sensor has one"));
  }
  std::string source = kind == "reward" ? kReward : kSearch;
  if (kind == "sensor") {
    source = dimension == 2 ? sensor_source(kRangeBearingIntro, kGuideRangeBearing, "MyRangeBearing", "my_range_bearing")
                            : sensor_source(kSensorIntro, kGuideSensor, "MySensor", "my_sensor");
  }
  std::string upper_kind = kind;
  for (char& c : upper_kind) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const std::string cls = camel_case(name) + (kind == "sensor" ? "Sensor" : kind == "reward" ? "Reward" : "Search");
  return {{name + ".cpp", fill(source, name, cls, upper_kind)},
          {name + "_conformance_test.cpp", fill(kConformance, name, camel_case(name), upper_kind)},
          {"CMakeLists.txt", fill(kCMake, name, cls, upper_kind)}};
}

std::vector<TemplateFile> write_plugin_project(const std::string& kind, const std::string& name,
                                               const std::filesystem::path& folder, int dimension) {
  const auto files = plugin_template(kind, name, dimension);
  // Nothing is overwritten: an author's edits are not lost to a second run.
  for (const auto& f : files) {
    if (std::filesystem::exists(folder / f.path)) {
      throw ParameterError("plugins new: " + (folder / f.path).string() + " exists; nothing was written");
    }
  }
  std::filesystem::create_directories(folder);
  for (const auto& f : files) write_file_atomically(folder / f.path, f.text);
  return files;
}

}  // namespace infosched::app
