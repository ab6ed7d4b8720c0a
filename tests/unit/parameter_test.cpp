#include "infosched/parameters/parameter.hpp"

#include <gtest/gtest.h>

#include "infosched/errors.hpp"

namespace infosched {
namespace {

ParameterSchema schema() {
  return {ParameterSpec::real("sigma_deg", "deg", "noise").defaults_to(3.0).greater_than(0.0),
          ParameterSpec::integer("count", "", "n").at_least(1),
          ParameterSpec::string("mode", "m").defaults_to(std::string("fast")).one_of({"fast", "exact"})};
}

std::string message_of(const std::map<std::string, ParameterValue>& given) {
  try {
    ParameterSet::resolve(schema(), given);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParameterSet, FillsDefaultsAndConvertsIntegersToReals) {
  const auto p = ParameterSet::resolve(schema(), {{"count", std::int64_t{2}}, {"sigma_deg", std::int64_t{5}}});
  EXPECT_DOUBLE_EQ(p.real("sigma_deg"), 5.0);
  EXPECT_EQ(p.integer("count"), 2);
  EXPECT_EQ(p.string("mode"), "fast");
}

TEST(ParameterSet, NamesEachProblem) {
  EXPECT_NE(message_of({{"count", std::int64_t{1}}, {"sigma_dg", 1.0}}).find("unknown parameter 'sigma_dg' (did you mean 'sigma_deg'?)"), std::string::npos);
  EXPECT_NE(message_of({}).find("missing required parameter 'count'"), std::string::npos);
  EXPECT_NE(message_of({{"count", 1.5}}).find("must be an integer >= 1"), std::string::npos);
  EXPECT_NE(message_of({{"count", std::int64_t{0}}}).find("got 0"), std::string::npos);
  EXPECT_NE(message_of({{"count", std::int64_t{1}}, {"sigma_deg", -1.0}}).find("must be a real number > 0 (deg), got -1"), std::string::npos);
  EXPECT_NE(message_of({{"count", std::int64_t{1}}, {"mode", std::string("exakt")}}).find("did you mean \"exact\""), std::string::npos);
}

TEST(ParameterSpec, DescribesWhatIsAllowed) {
  auto s = ParameterSpec::real("alpha", "", "order").greater_than(0).less_than(1);
  EXPECT_EQ(s.allowed(), "a real number in (0, 1)");
  EXPECT_EQ(s.check(1.0), "must be a real number in (0, 1), got 1");
  EXPECT_EQ(s.check(std::string("x")), "must be a real number in (0, 1), got \"x\"");
  EXPECT_EQ(s.check(0.5), "");
}

TEST(ParameterSet, TypedAccessRejectsTheWrongType) {
  const auto p = ParameterSet::resolve(schema(), {{"count", std::int64_t{2}}});
  EXPECT_THROW(p.boolean("count"), ParameterError);
  EXPECT_THROW(p.real("nope"), ParameterError);
}

TEST(ParseValue, ReadsTheDeclaredTypeAndNamesWhatIsAllowed) {
  const auto real = ParameterSpec::real("sigma_deg", "deg", "noise").defaults_to(1.0);
  const auto count = ParameterSpec::integer("components", "", "count").defaults_to(std::int64_t{3});
  const auto flag = ParameterSpec::boolean("robust", "flag").defaults_to(false);
  const auto name = ParameterSpec::string("mode", "mode").defaults_to(std::string("a"));
  const auto list = ParameterSpec::real_list("ranges", "m", "list").defaults_to(std::vector<double>{1.0});
  EXPECT_EQ(std::get<double>(parse_value(real, "0.5")), 0.5);
  EXPECT_EQ(std::get<double>(parse_value(real, "2")), 2.0);
  EXPECT_EQ(std::get<std::int64_t>(parse_value(count, "12")), 12);
  EXPECT_EQ(std::get<bool>(parse_value(flag, "true")), true);
  EXPECT_EQ(std::get<std::string>(parse_value(name, "3")), "3");  // a string stays a string
  EXPECT_EQ(std::get<std::vector<double>>(parse_value(list, "[1, 2.5,3]")), (std::vector<double>{1, 2.5, 3}));
  EXPECT_EQ(std::get<std::vector<double>>(parse_value(list, "4,5")), (std::vector<double>{4, 5}));
  for (const auto& [spec, text] : {std::pair{real, std::string("wide")}, {real, "0.5x"}, {real, "nan"}, {real, "inf"},
                                   {count, "1.5"}, {flag, "yes"}, {list, "[1,,2]"}}) {
    try {
      parse_value(spec, text);
      ADD_FAILURE() << spec.name << " accepted '" << text << "'";
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find("parameter '" + spec.name + "': cannot read '" + text + "' as"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace infosched
