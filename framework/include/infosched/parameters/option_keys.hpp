#pragma once
// The options of the core config (tracker, metrics), declared once with the
// machinery of plugin parameters: each key's section, name, type, unit,
// range, default and doc, bound to the field of the options struct it sets.
// The config reader, the struct's validate() and the reference tables of
// docs/config.md (`infosched reference`) all come from that one declaration.

#include <algorithm>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "infosched/parameters/parameter.hpp"

namespace infosched {

template <typename Options>
struct OptionKey {
  std::string section;  // the mapping it sits in under the block ("" for the block itself)
  ParameterSpec spec;   // its default is the field's value in Options{}
  std::function<ParameterValue(const Options&)> get;
  std::function<void(Options&, const ParameterValue&)> set;
  // Where the reader takes the default from when it is not the
  // declaration's own (defaulting_to): shown in the docs' default column.
  std::string default_note;

  bool required() const { return spec.required() && default_note.empty(); }

  // "split.max_pieces", or "max_hypotheses" at the top of the block.
  std::string path() const { return section.empty() ? spec.name : section + "." + spec.name; }
};

// A key bound to a field. `field` takes the options (const or not) and
// returns a reference to the field, e.g.
//   [](auto& o) -> auto& { return o.birth.min_range_m; }
// The declaration's default is the field's value in Options{}, so it is
// written once, in the struct; a `required` key has none (a config must
// give it).
template <typename Options, typename T, typename Field>
OptionKey<Options> bind_option(std::string section, Parameter<T> parameter, Field field, bool required = false) {
  using Stored = std::remove_cvref_t<decltype(field(std::declval<Options&>()))>;
  const Options defaults{};
  if (!required) parameter.defaults_to(static_cast<T>(field(defaults)));
  OptionKey<Options> key{std::move(section), parameter.spec(), {}, {}, {}};
  key.get = [field](const Options& o) { return ParameterValue(static_cast<T>(field(o))); };
  key.set = [field](Options& o, const ParameterValue& v) {
    if constexpr (std::is_same_v<T, double>) {
      // An integer given for a real.
      field(o) = static_cast<Stored>(std::holds_alternative<std::int64_t>(v) ? static_cast<double>(std::get<std::int64_t>(v))
                                                                             : std::get<double>(v));
    } else {
      field(o) = static_cast<Stored>(std::get<T>(v));
    }
  };
  return key;
}

// A key bound to a field of enum type, spelled in the config as one of
// `names` (which become the declaration's allowed values, in that order).
template <typename Options, typename Enum, typename Field>
OptionKey<Options> bind_enum_option(std::string section, Parameter<std::string> parameter, Field field,
                                    std::vector<std::pair<std::string, Enum>> names) {
  std::vector<std::string> spelled;
  for (const auto& [name, value] : names) spelled.push_back(name);
  parameter.one_of(spelled);
  const auto name_of = [names](Enum value) {
    for (const auto& [name, v] : names) {
      if (v == value) return name;
    }
    return std::string("?");
  };
  const Options defaults{};
  parameter.defaults_to(name_of(field(defaults)));
  OptionKey<Options> key{std::move(section), parameter.spec(), {}, {}, {}};
  key.get = [field, name_of](const Options& o) { return ParameterValue(name_of(field(o))); };
  key.set = [field, names](Options& o, const ParameterValue& v) {
    const std::string& given = std::get<std::string>(v);
    for (const auto& [name, value] : names) {
      if (name == given) field(o) = value;
    }
  };
  return key;
}

// The keys a declare function returns, built once on first use (one list
// per declare function): `return declared_once<&declare>();`.
template <auto declare>
const auto& declared_once() {
  static const auto keys = declare();
  return keys;
}

// The first key of `options` outside its declaration, as
// "split.max_pieces must be an integer in [1, 1000], got 0"; empty if none.
template <typename Options>
std::string check_options(const std::vector<OptionKey<Options>>& keys, const Options& options) {
  for (const auto& key : keys) {
    const std::string problem = key.spec.check(key.get(options));
    if (!problem.empty()) return key.path() + " " + problem;
  }
  return {};
}

// The declarations of one section, as a schema.
template <typename Options>
ParameterSchema section_schema(const std::vector<OptionKey<Options>>& keys, const std::string& section) {
  ParameterSchema schema;
  for (const auto& key : keys) {
    if (key.section == section) schema.push_back(key.spec);
  }
  return schema;
}

// The sections the keys sit in (not the block itself), in declaration order.
template <typename Options>
std::vector<std::string> sections_of(const std::vector<OptionKey<Options>>& keys) {
  std::vector<std::string> sections;
  for (const auto& key : keys) {
    if (!key.section.empty() && std::find(sections.begin(), sections.end(), key.section) == sections.end()) {
      sections.push_back(key.section);
    }
  }
  return sections;
}

// A key whose default the reader takes from elsewhere (the scenario's, a
// trajectory file's), documented as `note`: it has no default value of its
// own, and it may be left out.
template <typename Options>
OptionKey<Options> defaulting_to(OptionKey<Options> key, std::string note) {
  key.spec.default_value.reset();
  key.default_note = std::move(note);
  return key;
}

// One row of option_table: the key's path, its declaration, its default_note.
struct OptionRow {
  std::string path;
  ParameterSpec spec;
  std::string default_note;
};

std::string option_table_rows(const std::vector<OptionRow>& rows);

// A markdown reference table of a block's keys: | key | default | allowed | meaning |,
// each key written as block.section.name (section.name for an empty block).
template <typename Options>
std::string option_table(const std::string& block, const std::vector<OptionKey<Options>>& keys) {
  std::vector<OptionRow> rows;
  for (const auto& key : keys) rows.push_back({block.empty() ? key.path() : block + "." + key.path(), key.spec, key.default_note});
  return option_table_rows(rows);
}

}  // namespace infosched
