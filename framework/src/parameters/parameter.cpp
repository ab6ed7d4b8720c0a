#include "infosched/parameters/parameter.hpp"

#include <cmath>
#include <sstream>

#include "infosched/errors.hpp"
#include "infosched/util/suggest.hpp"

namespace infosched {

std::string_view to_string(ParameterType type) {
  switch (type) {
    case ParameterType::kReal: return "real";
    case ParameterType::kInteger: return "integer";
    case ParameterType::kBoolean: return "boolean";
    case ParameterType::kString: return "string";
    case ParameterType::kRealList: return "list of reals";
  }
  return "unknown";
}

static std::string number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string format_value(const ParameterValue& value) {
  struct Visitor {
    std::string operator()(double v) const { return number(v); }
    std::string operator()(std::int64_t v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return "\"" + v + "\""; }
    std::string operator()(const std::vector<double>& v) const {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number(v[i]);
      return s + "]";
    }
  };
  return std::visit(Visitor{}, value);
}

static ParameterSpec make(std::string name, ParameterType type, std::string unit,
                          std::string doc) {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = type;
  s.unit = std::move(unit);
  s.doc = std::move(doc);
  return s;
}

ParameterSpec ParameterSpec::real(std::string name, std::string unit, std::string doc) {
  return make(std::move(name), ParameterType::kReal, std::move(unit), std::move(doc));
}
ParameterSpec ParameterSpec::integer(std::string name, std::string unit, std::string doc) {
  return make(std::move(name), ParameterType::kInteger, std::move(unit), std::move(doc));
}
ParameterSpec ParameterSpec::boolean(std::string name, std::string doc) {
  return make(std::move(name), ParameterType::kBoolean, "", std::move(doc));
}
ParameterSpec ParameterSpec::string(std::string name, std::string doc) {
  return make(std::move(name), ParameterType::kString, "", std::move(doc));
}
ParameterSpec ParameterSpec::real_list(std::string name, std::string unit, std::string doc) {
  return make(std::move(name), ParameterType::kRealList, std::move(unit), std::move(doc));
}

ParameterSpec& ParameterSpec::defaults_to(ParameterValue value) {
  if (type == ParameterType::kReal && std::holds_alternative<std::int64_t>(value)) {
    value = static_cast<double>(std::get<std::int64_t>(value));
  }
  default_value = std::move(value);
  return *this;
}
ParameterSpec& ParameterSpec::at_least(double bound) {
  min = bound;
  min_exclusive = false;
  return *this;
}
ParameterSpec& ParameterSpec::greater_than(double bound) {
  min = bound;
  min_exclusive = true;
  return *this;
}
ParameterSpec& ParameterSpec::at_most(double bound) {
  max = bound;
  max_exclusive = false;
  return *this;
}
ParameterSpec& ParameterSpec::less_than(double bound) {
  max = bound;
  max_exclusive = true;
  return *this;
}
ParameterSpec& ParameterSpec::one_of(std::vector<std::string> allowed) {
  choices = std::move(allowed);
  return *this;
}

std::string ParameterSpec::allowed() const {
  std::string s;
  switch (type) {
    case ParameterType::kReal: s = "a real number"; break;
    case ParameterType::kInteger: s = "an integer"; break;
    case ParameterType::kBoolean: s = "true or false"; break;
    case ParameterType::kString: s = "a string"; break;
    case ParameterType::kRealList: s = "a list of real numbers"; break;
  }
  if (type == ParameterType::kRealList && (min || max)) s += ", each";
  if (min && max) {
    s += std::string(" in ") + (min_exclusive ? "(" : "[") + number(*min) + ", " + number(*max) +
         (max_exclusive ? ")" : "]");
  } else if (min) {
    s += std::string(min_exclusive ? " > " : " >= ") + number(*min);
  } else if (max) {
    s += std::string(max_exclusive ? " < " : " <= ") + number(*max);
  }
  if (!choices.empty()) s += ": one of " + join(choices);
  if (!unit.empty()) s += " (" + unit + ")";
  return s;
}

std::string ParameterSpec::check(const ParameterValue& value) const {
  const auto bounded = [&](double v) -> std::string {
    if (!std::isfinite(v)) return "must be finite, got " + number(v);
    const bool below = min && (min_exclusive ? v <= *min : v < *min);
    const bool above = max && (max_exclusive ? v >= *max : v > *max);
    if (below || above) return "must be " + allowed() + ", got " + number(v);
    return {};
  };
  switch (type) {
    case ParameterType::kReal:
      if (const auto* v = std::get_if<double>(&value)) return bounded(*v);
      if (const auto* v = std::get_if<std::int64_t>(&value)) {
        return bounded(static_cast<double>(*v));
      }
      break;
    case ParameterType::kInteger:
      if (const auto* v = std::get_if<std::int64_t>(&value)) {
        return bounded(static_cast<double>(*v));
      }
      break;
    case ParameterType::kBoolean:
      if (std::holds_alternative<bool>(value)) return {};
      break;
    case ParameterType::kString:
      if (const auto* v = std::get_if<std::string>(&value)) {
        if (choices.empty()) return {};
        for (const auto& c : choices)
          if (c == *v) return {};
        std::string hint = closest_match(*v, choices);
        return "must be one of " + join(choices) + ", got \"" + *v + "\"" +
               (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)");
      }
      break;
    case ParameterType::kRealList:
      if (const auto* v = std::get_if<std::vector<double>>(&value)) {
        for (std::size_t i = 0; i < v->size(); ++i) {
          std::string problem = bounded((*v)[i]);
          if (!problem.empty()) return "element " + std::to_string(i) + " " + problem;
        }
        return {};
      }
      break;
  }
  return "must be " + allowed() + ", got " + format_value(value);
}

const ParameterSpec* find_parameter(const ParameterSchema& schema, std::string_view name) {
  for (const auto& s : schema)
    if (s.name == name) return &s;
  return nullptr;
}

ParameterSet ParameterSet::resolve(const ParameterSchema& schema,
                                   const std::map<std::string, ParameterValue>& given) {
  std::vector<std::string> names;
  for (const auto& s : schema) names.push_back(s.name);
  ParameterSet out;
  for (const auto& [name, value] : given) {
    const ParameterSpec* spec = find_parameter(schema, name);
    if (spec == nullptr) {
      const std::string hint = closest_match(name, names);
      throw ParameterError("unknown parameter '" + name + "'" +
                           (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                           "; known parameters: " + (names.empty() ? "none" : join(names)));
    }
    const std::string problem = spec->check(value);
    if (!problem.empty()) throw ParameterError("parameter '" + name + "' " + problem);
    ParameterValue v = value;
    if (spec->type == ParameterType::kReal && std::holds_alternative<std::int64_t>(v)) {
      v = static_cast<double>(std::get<std::int64_t>(v));
    }
    out.set(name, std::move(v));
  }
  for (const auto& spec : schema) {
    if (out.has(spec.name)) continue;
    if (spec.required()) {
      throw ParameterError("missing required parameter '" + spec.name + "' (" + spec.allowed() +
                           ")");
    }
    out.set(spec.name, *spec.default_value);
  }
  return out;
}

bool ParameterSet::has(std::string_view name) const { return values_.find(name) != values_.end(); }

const ParameterValue& ParameterSet::at(std::string_view name) const {
  auto it = values_.find(name);
  if (it == values_.end()) {
    // Validation fills every declared parameter (given or default), so what
    // is missing was never declared.
    std::vector<std::string> declared;
    for (const auto& [key, value] : values_) declared.push_back(key);
    const std::string hint = closest_match(name, declared);
    throw UndeclaredParameterError(
        "reads parameter '" + std::string(name) + "', which it does not declare (it declares: " +
        (declared.empty() ? std::string("none") : join(declared)) + ")" +
        (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
  }
  return it->second;
}

template <typename T>
static const T& typed(const ParameterValue& v, std::string_view name, std::string_view type) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw ParameterError("parameter '" + std::string(name) + "' is not " + std::string(type));
}

double ParameterSet::real(std::string_view name) const {
  const auto& v = at(name);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return typed<double>(v, name, "a real");
}
std::int64_t ParameterSet::integer(std::string_view name) const {
  return typed<std::int64_t>(at(name), name, "an integer");
}
bool ParameterSet::boolean(std::string_view name) const {
  return typed<bool>(at(name), name, "a boolean");
}
const std::string& ParameterSet::string(std::string_view name) const {
  return typed<std::string>(at(name), name, "a string");
}
const std::vector<double>& ParameterSet::real_list(std::string_view name) const {
  return typed<std::vector<double>>(at(name), name, "a list of reals");
}

ParameterValue parse_value(const ParameterSpec& spec, const std::string& text) {
  const auto fail = [&]() -> ParameterError {
    return ParameterError("parameter '" + spec.name + "': cannot read '" + text + "' as " + spec.allowed());
  };
  const auto number = [&](const std::string& t) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(t, &used);
    } catch (const std::exception&) {
      throw fail();
    }
    if (used != t.size() || !std::isfinite(v)) throw fail();
    return v;
  };
  switch (spec.type) {
    case ParameterType::kReal:
      return number(text);
    case ParameterType::kInteger: {
      std::size_t used = 0;
      std::int64_t v = 0;
      try {
        v = std::stoll(text, &used);
      } catch (const std::exception&) {
        throw fail();
      }
      if (used != text.size()) throw fail();
      return v;
    }
    case ParameterType::kBoolean:
      if (text == "true") return true;
      if (text == "false") return false;
      throw fail();
    case ParameterType::kString:
      return text;
    case ParameterType::kRealList: {
      std::string body = text;
      if (body.size() >= 2 && body.front() == '[' && body.back() == ']') body = body.substr(1, body.size() - 2);
      std::vector<double> values;
      std::size_t start = 0;
      while (start <= body.size() && !body.empty()) {
        const std::size_t comma = body.find(',', start);
        std::string item = body.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        item.erase(0, item.find_first_not_of(' '));
        item.erase(item.find_last_not_of(' ') + 1);
        values.push_back(number(item));
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      return values;
    }
  }
  throw fail();
}

}  // namespace infosched
