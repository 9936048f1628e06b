#include "render_data.hpp"

#include <cctype>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace crowdsight::eval::data {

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
struct Parser {
  const std::string& t;
  std::size_t i = 0;
  int depth = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at byte " + std::to_string(i));
  }
  void ws() {
    while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
  }
  bool lit(const char* s) {
    const std::string_view v(s);
    if (t.compare(i, v.size(), v) == 0) {
      i += v.size();
      return true;
    }
    return false;
  }
  std::string str() {
    if (t[i] != '"') fail("expected string");
    ++i;
    std::string out;
    while (i < t.size() && t[i] != '"') {
      char c = t[i++];
      if (c == '\\') {
        if (i >= t.size()) fail("bad escape");
        c = t[i++];
        switch (c) {
          case 'n':
            out += '\n';
            break;
          case 't':
            out += '\t';
            break;
          case 'r':
            out += '\r';
            break;
          case 'b':
            out += '\b';
            break;
          case 'f':
            out += '\f';
            break;
          case 'u': {
            if (i + 4 > t.size()) fail("bad \\u escape");
            const unsigned cp = static_cast<unsigned>(std::stoul(t.substr(i, 4), nullptr, 16));
            i += 4;
            if (cp < 0x80) {
              out += static_cast<char>(cp);
            } else if (cp < 0x800) {
              out += static_cast<char>(0xC0 | (cp >> 6));
              out += static_cast<char>(0x80 | (cp & 0x3F));
            } else {
              out += static_cast<char>(0xE0 | (cp >> 12));
              out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
              out += static_cast<char>(0x80 | (cp & 0x3F));
            }
            break;
          }
          default:
            out += c;
        }
      } else {
        out += c;
      }
    }
    if (i >= t.size()) fail("unterminated string");
    ++i;
    return out;
  }
  Json value() {
    if (++depth > 200) fail("nesting too deep");
    ws();
    if (i >= t.size()) fail("unexpected end");
    Json j;
    const char c = t[i];
    if (c == '{') {
      j.type = Json::Type::Object;
      ++i;
      ws();
      if (i < t.size() && t[i] == '}') {
        ++i;
      } else {
        while (true) {
          ws();
          std::string k = str();
          ws();
          if (i >= t.size() || t[i] != ':') fail("expected ':'");
          ++i;
          j.obj.emplace_back(std::move(k), value());
          ws();
          if (i < t.size() && t[i] == ',') {
            ++i;
            continue;
          }
          if (i < t.size() && t[i] == '}') {
            ++i;
            break;
          }
          fail("expected ',' or '}'");
        }
      }
    } else if (c == '[') {
      j.type = Json::Type::Array;
      ++i;
      ws();
      if (i < t.size() && t[i] == ']') {
        ++i;
      } else {
        while (true) {
          j.arr.push_back(value());
          ws();
          if (i < t.size() && t[i] == ',') {
            ++i;
            continue;
          }
          if (i < t.size() && t[i] == ']') {
            ++i;
            break;
          }
          fail("expected ',' or ']'");
        }
      }
    } else if (c == '"') {
      j.type = Json::Type::String;
      j.s = str();
    } else if (lit("true")) {
      j.type = Json::Type::Bool;
      j.b = true;
    } else if (lit("false")) {
      j.type = Json::Type::Bool;
    } else if (lit("null")) {
      j.type = Json::Type::Null;
    } else {
      const char* begin = t.c_str() + i;
      char* end = nullptr;
      j.n = std::strtod(begin, &end);
      if (end == begin) fail("unexpected character");
      i += static_cast<std::size_t>(end - begin);
      j.type = Json::Type::Number;
    }
    --depth;
    return j;
  }
};
}  // namespace

Json parse_json(const std::string& text) {
  Parser p{text};
  Json j = p.value();
  p.ws();
  if (p.i != text.size()) p.fail("trailing characters");
  return j;
}

}  // namespace crowdsight::eval::data
