#include "infosched/io/run_fingerprint.hpp"

#include <cstdio>

#include "infosched/plugin/build_identity.hpp"
#include "infosched/version.hpp"

namespace infosched {

namespace {

// FNV-1a: stable across builds and platforms.
std::string digest(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

// Another build of a plugin may compute other numbers, its declared version
// the same: the library's bytes tell the builds apart.
std::string plugin_line(const PluginReference& r) {
  return "\nplugin=" + std::string(to_string(r.plugin.descriptor->kind)) + ":" + r.plugin.descriptor->name + "@" +
         r.plugin.descriptor->version + "#" + file_digest(r.plugin.library->path());
}

}  // namespace

std::string run_fingerprint(const std::string& config_text, std::uint64_t seed,
                            std::span<const std::string> policies_run, const ExperimentConfig& config) {
  std::string key = config_text + "\nseed=" + std::to_string(seed);
  for (const auto& name : policies_run) key += "\npolicy=" + name;
  for (const auto& platform : config.sensor_plugins)
    for (const auto& sensor : platform) key += plugin_line(sensor);
  for (const auto& policy : config.policies) {
    if (policy.reward) key += plugin_line(*policy.reward);
    key += plugin_line(policy.search);
  }
  // The record format changes when a record holds something older ones lack
  // and cannot default (6: each appearing target's time to first track).
  key += "\nframework=" + std::string(library_version()) + "#" + file_digest(core_library_file()) +
         "\nrecord_format=6";
  return digest(key);
}

}  // namespace infosched
