// Typed parameter handles: one declaration is the schema entry and the key
// the value is read with, and the value comes back with the declared type.

#include <gtest/gtest.h>

#include <string>
#include <type_traits>

#include "infosched/errors.hpp"
#include "infosched/parameters/parameter.hpp"

namespace infosched {
namespace {

const Parameter<double> kSigma = Parameter<double>("sigma_deg", "deg", "noise").defaults_to(3.0).greater_than(0.0);
const Parameter<std::int64_t> kCount = Parameter<std::int64_t>("count", "", "n").defaults_to(4).at_least(1).at_most(9);
const Parameter<bool> kRobust = Parameter<bool>("robust", "use a robust loss").defaults_to(false);
const Parameter<std::string> kMode = Parameter<std::string>("mode", "m").defaults_to("fast").one_of({"fast", "exact"});
const Parameter<std::vector<double>> kGains = Parameter<std::vector<double>>("gains", "", "g").defaults_to({1.0, 2.0});

TEST(TypedParameter, DeclaresTheSameSpecAsTheUntypedBuilder) {
  const ParameterSpec untyped = ParameterSpec::real("sigma_deg", "deg", "noise").defaults_to(3.0).greater_than(0.0);
  const ParameterSpec& typed = kSigma;
  EXPECT_EQ(typed.name, untyped.name);
  EXPECT_EQ(typed.type, untyped.type);
  EXPECT_EQ(typed.allowed(), untyped.allowed());
  EXPECT_EQ(format_value(*typed.default_value), format_value(*untyped.default_value));
  // An integer default of an integer parameter is stored as an integer.
  EXPECT_TRUE(std::holds_alternative<std::int64_t>(*kCount.spec().default_value));
  EXPECT_EQ(kCount.spec().allowed(), "an integer in [1, 9]");
  EXPECT_EQ(kMode.spec().allowed(), "a string: one of fast, exact");
}

TEST(TypedParameter, ReadsEachValueWithItsDeclaredType) {
  const ParameterSchema schema{kSigma, kCount, kRobust, kMode, kGains};
  const ParameterSet p = ParameterSet::resolve(
      schema, {{"sigma_deg", std::int64_t{2}}, {"robust", true}, {"mode", std::string("exact")}});
  static_assert(std::is_same_v<decltype(p[kSigma]), double>);
  static_assert(std::is_same_v<decltype(p[kCount]), std::int64_t>);
  static_assert(std::is_same_v<decltype(p[kMode]), const std::string&>);
  EXPECT_DOUBLE_EQ(p[kSigma], 2.0);  // an integer given for a real
  EXPECT_EQ(p[kCount], 4);           // the default
  EXPECT_TRUE(p[kRobust]);
  EXPECT_EQ(p[kMode], "exact");
  EXPECT_EQ(p[kGains], (std::vector<double>{1.0, 2.0}));
}

TEST(TypedParameter, TheDeclarationValidatesTheConfig) {
  const ParameterSchema schema{kSigma, kMode};
  try {
    ParameterSet::resolve(schema, {{"mode", std::string("slow")}});
    FAIL() << "accepted a mode outside one_of";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("mode"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fast, exact"), std::string::npos) << e.what();
  }
}

TEST(TypedParameter, ReadingAHandleThatWasNotDeclaredNamesBoth) {
  // The schema declares sigma_deg; the plugin reads with another handle.
  const Parameter<double> other = Parameter<double>("sigma_m", "m", "noise").defaults_to(1.0);
  const ParameterSet p = ParameterSet::resolve(ParameterSchema{kSigma}, {});
  try {
    (void)p[other];
    FAIL() << "read an undeclared parameter";
  } catch (const UndeclaredParameterError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'sigma_m'"), std::string::npos) << what;
    EXPECT_NE(what.find("sigma_deg"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace infosched
