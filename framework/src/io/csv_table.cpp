#include "io/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "infosched/util/suggest.hpp"

namespace infosched::io {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

CsvTable::Row split_line(std::string_view line, int number) {
  CsvTable::Row row;
  row.line = number;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(line.find(',', start), line.size());
    std::size_t a = start, b = end;
    while (a < b && is_blank(line[a])) ++a;
    while (b > a && is_blank(line[b - 1])) --b;
    row.cells.emplace_back(line.substr(a, b - a));
    row.columns.push_back(static_cast<int>(a) + 1);
    if (end == line.size()) break;
    start = end + 1;
  }
  return row;
}

}  // namespace

std::optional<double> parse_number(std::string_view s) {
  double v = 0.0;
  const auto [end, err] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || err != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

CsvTable CsvTable::read(const std::filesystem::path& file, std::string_view what, std::string_view header_hint) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw ConfigError(SourceLocation{name, 0, 0, ""}, "no such " + std::string(what));
  if (std::filesystem::is_directory(file, ec)) {
    throw ConfigError(SourceLocation{name, 0, 0, ""}, "is a directory, not a " + std::string(what));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(SourceLocation{name, 0, 0, ""}, "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), name, what, header_hint);
}

CsvTable CsvTable::parse(std::string text, const std::string& name, std::string_view what,
                         std::string_view header_hint) {
  CsvTable t;
  t.file_ = name;
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 byte-order mark
  std::size_t start = 0;
  int number = 0;
  bool have_header = false;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    start = end + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] == '#') continue;
    Row row = split_line(line, number);
    if (!have_header) {
      t.header_ = std::move(row);
      have_header = true;
      for (std::size_t i = 0; i < t.header_.cells.size(); ++i) {
        const auto& cell = t.header_.cells[i];
        if (cell.empty()) t.fail(number, t.header_.columns[i], "empty column name in the header");
        if (std::find(t.header_.cells.begin(), t.header_.cells.begin() + static_cast<std::ptrdiff_t>(i), cell) !=
            t.header_.cells.begin() + static_cast<std::ptrdiff_t>(i)) {
          t.fail(number, t.header_.columns[i], "column '" + cell + "' given twice");
        }
      }
      continue;
    }
    if (row.cells.size() != t.header_.cells.size()) {
      t.fail(number, 1, "expected " + std::to_string(t.header_.cells.size()) + " columns (as the header on line " +
                            std::to_string(t.header_.line) + "), got " + std::to_string(row.cells.size()));
    }
    t.rows_.push_back(std::move(row));
  }
  if (!have_header) {
    t.fail(0, 0, "the " + std::string(what) + " is empty; expected a header row" +
                     (header_hint.empty() ? "" : " " + std::string(header_hint)));
  }
  return t;
}

std::optional<std::size_t> CsvTable::column(std::string_view name) const {
  const auto it = std::find(header_.cells.begin(), header_.cells.end(), name);
  if (it == header_.cells.end()) return std::nullopt;
  return static_cast<std::size_t>(it - header_.cells.begin());
}

std::size_t CsvTable::require(std::string_view name) const {
  if (const auto i = column(name)) return *i;
  const std::string hint = closest_match(name, header_.cells);
  fail(header_.line, 1, "missing column '" + std::string(name) + "'" +
                            (hint.empty() ? "" : " (is '" + hint + "' a misspelling of it?)") +
                            "; the header has: " + join(header_.cells));
}

void CsvTable::allow_columns(const std::vector<std::string>& allowed) const {
  for (std::size_t i = 0; i < header_.cells.size(); ++i) {
    const std::string& name = header_.cells[i];
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    const std::string hint = closest_match(name, allowed);
    fail(header_.line, header_.columns[i],
         "unknown column '" + name + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
             "; allowed: " + join(allowed));
  }
}

void CsvTable::fail(int line, int column, const std::string& problem) const {
  throw ConfigError(SourceLocation{file_, line, column, ""}, problem);
}

void CsvTable::fail(const Row& row, std::size_t cell, const std::string& problem) const {
  fail(row.line, row.columns[cell], header_.cells[cell] + ": " + problem);
}

double CsvTable::number(const Row& row, std::size_t index) const {
  const std::optional<double> v = parse_number(row.cells[index]);
  if (!v) fail(row, index, "expected a finite number, got '" + row.cells[index] + "'");
  return *v;
}

}  // namespace infosched::io
