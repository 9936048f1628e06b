// Internal readers for the report: CSV tables read by header name (extra columns ignored) and
// summary.json (parsed by nlohmann-json, held as a small tree the plots and the page walk). Both are
// lenient about what they do not use and strict about syntax.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace crowdsight::eval::data {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// Column index of `name`, or -1.
  int col(const std::string& name) const;
  /// Cell as a number; nullopt when the column is absent, the cell empty or not a number.
  std::optional<double> num(std::size_t row, int col) const;
  std::string str(std::size_t row, int col) const;
};

/// Read a CSV file (comma separated, first line = header, optional double quotes). Throws
/// std::runtime_error if the file cannot be read.
Csv read_csv(const std::string& path);
Csv parse_csv(const std::string& text);

struct Json {
  enum class Type { Null, Bool, Number, String, Array, Object };
  Type type = Type::Null;
  bool b = false;
  double n = 0.0;
  std::string s;
  std::vector<Json> arr;
  std::vector<std::pair<std::string, Json>> obj;  ///< in file order

  const Json* get(const std::string& key) const;  ///< object member or nullptr
  /// Number at `key` (object) or nullopt (absent, null, not a number).
  std::optional<double> number(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback = "") const;
  bool is_object() const { return type == Type::Object; }
};

/// Read and parse a JSON file (nlohmann-json). Throws std::runtime_error if it cannot be read and
/// sim::InputError `path:line: json: not valid JSON (...)` on a syntax error.
Json read_json(const std::string& path);

/// The reading the report and its plots show: summary.json's `paper_table` (first confirmation, Self
/// excluded, location reading: table.md's and the README's), or the top level (issue 3's fields, Self
/// included) for a summary written before it. Its `bands`, `predictions`, `incorrect_pct`, `unseen_pct`.
const Json& paper_reading(const Json& summary);
std::string read_text(const std::string& path);

}  // namespace crowdsight::eval::data
