#pragma once
// The one reader of every CSV input (measurement logs, trajectories): a header
// row of column names, then rows of as many cells. Accepts LF and CRLF line
// ends and a UTF-8 byte-order mark; skips blank lines and lines starting with
// '#'; trims spaces and tabs around cells. Every problem is a ConfigError
// naming the file, line and column. Private to the core library.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "infosched/errors.hpp"

namespace infosched::io {

// A finite number written in full (no trailing characters), else nothing.
std::optional<double> parse_number(std::string_view text);

class CsvTable {
 public:
  struct Row {
    int line = 0;
    std::vector<std::string> cells;
    std::vector<int> columns;  // 1-based character column where each cell starts
  };

  // Reads and splits the whole file. `what` names the file's kind in
  // messages ("measurement log"). Fails on a missing, unreadable or empty
  // file, a header naming a column twice and a row with the wrong number of
  // cells. `header_hint` says what the header should be, for an empty file.
  static CsvTable read(const std::filesystem::path& file, std::string_view what,
                       std::string_view header_hint = "");
  // The same from text; `name` stands for the file.
  static CsvTable parse(std::string text, const std::string& name, std::string_view what,
                        std::string_view header_hint = "");

  const std::string& file() const { return file_; }
  const std::vector<std::string>& header() const { return header_.cells; }
  const std::vector<Row>& rows() const { return rows_; }

  std::optional<std::size_t> column(std::string_view name) const;
  // Fails naming the header line if the column is missing.
  std::size_t require(std::string_view name) const;
  // Fails on a header column not in `allowed`, listing them.
  void allow_columns(const std::vector<std::string>& allowed) const;

  [[noreturn]] void fail(int line, int column, const std::string& problem) const;
  [[noreturn]] void fail(const Row& row, std::size_t cell, const std::string& problem) const;
  // The finite number in `row` at column `index`; fails naming the column.
  double number(const Row& row, std::size_t index) const;

 private:
  std::string file_;
  Row header_;
  std::vector<Row> rows_;
};

}  // namespace infosched::io
