// The small CSV helpers shared by the dataset importer and the offline-log reader.
#pragma once

#include <crowdsight/sim/diagnostics.hpp>

#include <cstddef>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace crowdsight::sim {

/// `s` without leading/trailing blanks (space, tab, CR, LF).
inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

/// Comma-separated fields of one line, each trimmed; a trailing comma yields an empty last field.
inline std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream ss(line);
  while (std::getline(ss, cur, ',')) out.push_back(trim(cur));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

/// The fields of a header line: split_csv without a leading UTF-8 byte-order mark (spreadsheets write one).
inline std::vector<std::string> split_csv_header(const std::string& line) {
  const bool bom = line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0;
  return split_csv(bom ? trim(line.substr(3)) : line);
}

/// Column index by name of a header's fields (split_csv_header); a name given twice is bad input naming
/// `path:line` and both fields (empty names, e.g. from a trailing comma, may repeat).
inline std::map<std::string, std::size_t> header_columns(const std::vector<std::string>& names,
                                                         const std::string& path, int line) {
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!names[i].empty() && col.count(names[i]))
      throw InputError(Diagnostic{path, line, names[i],
                                  "column '" + names[i] + "' appears twice in the header (fields " +
                                      std::to_string(col[names[i]] + 1) + " and " + std::to_string(i + 1) +
                                      ")"});
    col[names[i]] = i;
  }
  return col;
}

/// "found: a, b, c" for a message about a header that lacks a column (a lone field holding ';' or tabs says
/// the file is not comma-separated).
inline std::string header_found(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  if (names.size() == 1 && names[0].find_first_of(";\t") != std::string::npos)
    return "found one field '" + s + "': fields must be separated by commas";
  return "found: " + s;
}

}  // namespace crowdsight::sim
