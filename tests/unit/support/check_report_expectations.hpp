#pragma once
// Expectations on conformance reports, for the tests that prove each check
// can fail: a correct double passes every check; a broken one fails its own.

#include <gtest/gtest.h>

#include <string>

#include "infosched/conformance/checks.hpp"

namespace infosched::test {

inline void expect_all_pass(const conformance::CheckReport& report, const std::string& what) {
  for (const auto& r : report) EXPECT_TRUE(r.passed) << "the correct " << what << " failed " << r.name << ": " << r.detail;
}

inline void expect_check_fails(const conformance::CheckReport& report, const std::string& check,
                               const std::string& what) {
  bool found = false;
  for (const auto& r : report) {
    if (r.name != check) continue;
    found = true;
    EXPECT_FALSE(r.passed) << check << " passed a " << what << " built to fail it";
  }
  EXPECT_TRUE(found) << "no check named " << check;
}

}  // namespace infosched::test
