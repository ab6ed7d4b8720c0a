#pragma once
// Plugin parameters, declared once: the declaration gives the config schema,
// the validation, the defaults and the documentation (`plugins describe`),
// and, as a typed handle (Parameter<T> below), the value the constructor
// reads, so a parameter's name is written in one place.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace infosched {

enum class ParameterType { kReal, kInteger, kBoolean, kString, kRealList };

// "real", "integer", "boolean", "string", "list of reals".
std::string_view to_string(ParameterType type);

using ParameterValue = std::variant<double, std::int64_t, bool, std::string, std::vector<double>>;

// One declared parameter. Build with the named constructors and chain the
// constraints, e.g. ParameterSpec::real("sigma_deg", "deg", "bearing noise std")
//                       .defaults_to(3.0).greater_than(0.0)
struct ParameterSpec {
  std::string name;
  ParameterType type = ParameterType::kReal;
  std::optional<ParameterValue> default_value;  // none: the parameter is required
  std::optional<double> min;                    // numbers and list elements
  bool min_exclusive = false;
  std::optional<double> max;
  bool max_exclusive = false;
  std::vector<std::string> choices;  // strings: the allowed values (empty: any)
  std::string unit;                  // e.g. "deg", "m", "" for none
  std::string doc;                   // one line

  static ParameterSpec real(std::string name, std::string unit, std::string doc);
  static ParameterSpec integer(std::string name, std::string unit, std::string doc);
  static ParameterSpec boolean(std::string name, std::string doc);
  static ParameterSpec string(std::string name, std::string doc);
  static ParameterSpec real_list(std::string name, std::string unit, std::string doc);

  ParameterSpec& defaults_to(ParameterValue value);
  ParameterSpec& at_least(double bound);
  ParameterSpec& greater_than(double bound);
  ParameterSpec& at_most(double bound);
  ParameterSpec& less_than(double bound);
  ParameterSpec& one_of(std::vector<std::string> allowed);

  bool required() const { return !default_value.has_value(); }

  // What values are allowed, for messages and docs: "a real number > 0 (deg)".
  std::string allowed() const;

  // Empty if `value` has the right type and satisfies the constraints, else
  // what is wrong ("must be > 0, got -1").
  std::string check(const ParameterValue& value) const;
};

using ParameterSchema = std::vector<ParameterSpec>;

// The spec named `name`, or nullptr.
const ParameterSpec* find_parameter(const ParameterSchema& schema, std::string_view name);

// A value as YAML would spell it: 3, 0.5, true, "aoa", [1, 2].
std::string format_value(const ParameterValue& value);

// `text` read as the declared type of `spec` (a command-line value: 3, 0.5,
// true, aoa, [1, 2] or 1,2). Throws ParameterError naming the parameter and
// what it allows if the text is not of that type; the constraints are checked
// later, by ParameterSet::resolve.
ParameterValue parse_value(const ParameterSpec& spec, const std::string& text);

// One declared parameter as a typed handle: name, unit, doc, default and
// range in one declaration, which is both the schema entry and the key its
// value is read with, so the name is never written twice and the value
// comes back with the declared type:
//   const auto kSigma = Parameter<double>("sigma_deg", "deg", "bearing noise std").defaults_to(3.0).greater_than(0.0);
//   ParameterSchema schema{kSigma};        // declares it
//   double sigma = params[kSigma];         // reads it
// T is double, std::int64_t, bool, std::string or std::vector<double>.
template <typename T>
class Parameter {
  static constexpr bool kNumber = std::is_same_v<T, double> || std::is_same_v<T, std::int64_t>;
  static constexpr bool kList = std::is_same_v<T, std::vector<double>>;
  static_assert(kNumber || kList || std::is_same_v<T, bool> || std::is_same_v<T, std::string>,
                "Parameter<T>: T must be double, std::int64_t, bool, std::string or std::vector<double>");

 public:
  // A number or list of numbers, with its unit ("" for none).
  Parameter(std::string name, std::string unit, std::string doc)
    requires(kNumber || kList)
      : spec_(declare(std::move(name), std::move(unit), std::move(doc))) {}
  // A boolean or string.
  Parameter(std::string name, std::string doc)
    requires(!kNumber && !kList)
      : spec_(declare(std::move(name), "", std::move(doc))) {}

  Parameter& defaults_to(T value) {
    spec_.defaults_to(ParameterValue(std::move(value)));
    return *this;
  }
  Parameter& at_least(double bound) requires(kNumber || kList) { spec_.at_least(bound); return *this; }
  Parameter& greater_than(double bound) requires(kNumber || kList) { spec_.greater_than(bound); return *this; }
  Parameter& at_most(double bound) requires(kNumber || kList) { spec_.at_most(bound); return *this; }
  Parameter& less_than(double bound) requires(kNumber || kList) { spec_.less_than(bound); return *this; }
  Parameter& one_of(std::vector<std::string> allowed) requires std::is_same_v<T, std::string> {
    spec_.one_of(std::move(allowed));
    return *this;
  }

  const std::string& name() const { return spec_.name; }
  const ParameterSpec& spec() const { return spec_; }
  operator const ParameterSpec&() const { return spec_; }  // a schema entry

 private:
  static ParameterSpec declare(std::string name, std::string unit, std::string doc) {
    if constexpr (std::is_same_v<T, double>) return ParameterSpec::real(std::move(name), std::move(unit), std::move(doc));
    if constexpr (std::is_same_v<T, std::int64_t>) {
      return ParameterSpec::integer(std::move(name), std::move(unit), std::move(doc));
    }
    if constexpr (kList) return ParameterSpec::real_list(std::move(name), std::move(unit), std::move(doc));
    if constexpr (std::is_same_v<T, bool>) return ParameterSpec::boolean(std::move(name), std::move(doc));
    if constexpr (std::is_same_v<T, std::string>) return ParameterSpec::string(std::move(name), std::move(doc));
  }
  ParameterSpec spec_;
};

// Validated parameter values handed to a plugin's factory: every declared
// parameter is present (defaults filled in) with its declared type.
class ParameterSet {
 public:
  ParameterSet() = default;

  // Validates `given` against `schema`, fills defaults. Throws ParameterError on
  // an unknown, missing, mistyped or out-of-range parameter (message names the
  // parameter and what is allowed). Integers are accepted for real parameters.
  static ParameterSet resolve(const ParameterSchema& schema,
                              const std::map<std::string, ParameterValue>& given);

  bool has(std::string_view name) const;
  // Typed access; throw ParameterError if absent or of another type.
  double real(std::string_view name) const;
  std::int64_t integer(std::string_view name) const;
  bool boolean(std::string_view name) const;
  const std::string& string(std::string_view name) const;
  const std::vector<double>& real_list(std::string_view name) const;

  // The value of a declared parameter, read with its typed handle (see
  // Parameter<T>); throws UndeclaredParameterError if the plugin did not
  // declare it, like the reads by name.
  template <typename T>
  decltype(auto) operator[](const Parameter<T>& p) const {
    if constexpr (std::is_same_v<T, double>) return real(p.name());
    if constexpr (std::is_same_v<T, std::int64_t>) return integer(p.name());
    if constexpr (std::is_same_v<T, bool>) return boolean(p.name());
    if constexpr (std::is_same_v<T, std::string>) return string(p.name());
    if constexpr (std::is_same_v<T, std::vector<double>>) return real_list(p.name());
  }

  const std::map<std::string, ParameterValue, std::less<>>& values() const { return values_; }
  void set(std::string name, ParameterValue value) { values_[std::move(name)] = std::move(value); }

 private:
  const ParameterValue& at(std::string_view name) const;
  std::map<std::string, ParameterValue, std::less<>> values_;
};

}  // namespace infosched
