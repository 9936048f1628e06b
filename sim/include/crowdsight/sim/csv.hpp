// The small CSV helpers shared by the dataset importer and the offline-log reader.
#pragma once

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

}  // namespace crowdsight::sim
