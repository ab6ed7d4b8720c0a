#pragma once
// The ConfigError a config text raises when read with `registry`; a test
// failure (and an empty error) if it reads without one.

#include <gtest/gtest.h>

#include <string>

#include "infosched/config/experiment_config.hpp"

namespace infosched::test {

inline ConfigError config_error_of(const std::string& text, PluginRegistry registry) {
  try {
    load_experiment_config_from_string(text, "bad.yaml", registry);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return ConfigError({}, "none");
}

}  // namespace infosched::test
