#include "render_data.hpp"

#include <crowdsight/sim/diagnostics.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace crowdsight::eval::data {

const Json& paper_reading(const Json& summary) {
  const Json* t = summary.get("paper_table");
  return t ? *t : summary;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {
std::vector<std::string> split_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}
}  // namespace

int Csv::col(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

std::string Csv::str(std::size_t row, int c) const {
  if (c < 0 || row >= rows.size() || static_cast<std::size_t>(c) >= rows[row].size()) return {};
  return rows[row][static_cast<std::size_t>(c)];
}

std::optional<double> Csv::num(std::size_t row, int c) const {
  const std::string s = str(row, c);
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') return std::nullopt;
  return v;
}

Csv parse_csv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto cells = split_line(line);
    if (first) {
      for (auto& h : cells) {
        while (!h.empty() && std::isspace(static_cast<unsigned char>(h.back()))) h.pop_back();
        while (!h.empty() && std::isspace(static_cast<unsigned char>(h.front()))) h.erase(h.begin());
      }
      csv.header = std::move(cells);
      first = false;
    } else {
      csv.rows.push_back(std::move(cells));
    }
  }
  return csv;
}

Csv read_csv(const std::string& path) {
  return parse_csv(read_text(path));
}

const Json* Json::get(const std::string& key) const {
  if (type != Type::Object) return nullptr;
  for (const auto& [k, v] : obj)
    if (k == key) return &v;
  return nullptr;
}

std::optional<double> Json::number(const std::string& key) const {
  const Json* j = get(key);
  if (!j || j->type != Type::Number) return std::nullopt;
  return j->n;
}

std::string Json::string(const std::string& key, const std::string& fallback) const {
  const Json* j = get(key);
  return j && j->type == Type::String ? j->s : fallback;
}

namespace {
Json from_nlohmann(const nlohmann::ordered_json& v) {
  Json j;
  switch (v.type()) {
    case nlohmann::ordered_json::value_t::null:
    case nlohmann::ordered_json::value_t::discarded:
      break;
    case nlohmann::ordered_json::value_t::boolean:
      j.type = Json::Type::Bool;
      j.b = v.get<bool>();
      break;
    case nlohmann::ordered_json::value_t::number_integer:
    case nlohmann::ordered_json::value_t::number_unsigned:
    case nlohmann::ordered_json::value_t::number_float:
      j.type = Json::Type::Number;
      j.n = v.get<double>();
      break;
    case nlohmann::ordered_json::value_t::string:
      j.type = Json::Type::String;
      j.s = v.get<std::string>();
      break;
    case nlohmann::ordered_json::value_t::array:
      j.type = Json::Type::Array;
      j.arr.reserve(v.size());
      for (const auto& e : v) j.arr.push_back(from_nlohmann(e));
      break;
    case nlohmann::ordered_json::value_t::object:
      j.type = Json::Type::Object;
      j.obj.reserve(v.size());
      for (const auto& [k, e] : v.items()) j.obj.emplace_back(k, from_nlohmann(e));
      break;
    case nlohmann::ordered_json::value_t::binary:
      throw std::runtime_error("JSON: unexpected binary value");
  }
  return j;
}
}  // namespace

Json read_json(const std::string& path) {
  const std::string text = read_text(path);
  try {
    return from_nlohmann(nlohmann::ordered_json::parse(text));
  } catch (const nlohmann::ordered_json::parse_error& e) {
    const auto upto = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const int line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(upto), '\n'));
    std::string what = e.what();
    if (const auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    throw sim::InputError(sim::Diagnostic{path, line, "json", "not valid JSON (" + what + ")"});
  }
}

}  // namespace crowdsight::eval::data
