#pragma once
// The outcome of one conformance check. The checks are plain functions so that
// `infosched plugins check` and the GoogleTest suites run the same code.

#include <string>
#include <vector>

namespace infosched::conformance {

struct CheckResult {
  std::string name;      // e.g. "jacobian_matches_finite_differences"
  bool passed = false;
  bool skipped = false;  // not applicable to this plugin (passed is true then)
  std::string detail;    // what was measured; why it failed

  static CheckResult pass(std::string name, std::string detail = {}) {
    return {std::move(name), true, false, std::move(detail)};
  }
  static CheckResult fail(std::string name, std::string detail) {
    return {std::move(name), false, false, std::move(detail)};
  }
  static CheckResult skip(std::string name, std::string why) {
    return {std::move(name), true, true, std::move(why)};
  }
};

using CheckReport = std::vector<CheckResult>;

inline bool all_passed(const CheckReport& report) {
  for (const auto& r : report)
    if (!r.passed) return false;
  return true;
}

}  // namespace infosched::conformance
