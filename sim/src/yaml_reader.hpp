// Strict, error-collecting access to yaml-cpp nodes (private to the scenario loader).
// Every read records the key as used; finish() reports the keys nobody asked for.
#pragma once

#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace crowdsight::sim::detail {

/// Collects diagnostics for one file.
class Sink {
 public:
  explicit Sink(std::string file) : file_(std::move(file)) {}
  void error(const YAML::Node& node, const std::string& key, const std::string& message) {
    error(line_of(node), key, message);
  }
  void error(int line, const std::string& key, const std::string& message) {
    diagnostics_.push_back({file_, line, key, message});
  }
  static int line_of(const YAML::Node& node) {
    if (!node.IsDefined()) return 0;
    const int l = node.Mark().line;
    return l >= 0 ? l + 1 : 0;
  }
  const std::string& file() const { return file_; }
  std::vector<Diagnostic>& diagnostics() { return diagnostics_; }

 private:
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

inline const char* kind_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Null:
      return "null";
    default:
      return "undefined";
  }
}

/// Typed scalar decoding with finite-number checks. Returns false (and reports) on failure.
inline bool decode(Sink& sink, const YAML::Node& n, const std::string& key, double& out) {
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
    sink.error(
        n, key,
        std::string("expected a number, got ") + (n.IsScalar() ? "'" + n.Scalar() + "'" : kind_name(n)));
    return false;
  }
  if (!std::isfinite(v)) {
    sink.error(n, key, "expected a finite number, got '" + n.Scalar() + "'");
    return false;
  }
  out = v;
  return true;
}

inline bool decode(Sink& sink, const YAML::Node& n, const std::string& key, int& out) {
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v) || v != std::floor(v) ||
      std::fabs(v) > 1e9) {
    sink.error(
        n, key,
        std::string("expected an integer, got ") + (n.IsScalar() ? "'" + n.Scalar() + "'" : kind_name(n)));
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

inline bool decode(Sink& sink, const YAML::Node& n, const std::string& key, std::uint64_t& out) {
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 19) {
    sink.error(
        n, key,
        std::string("expected a non-negative integer, got ") + (n.IsScalar() ? "'" + s + "'" : kind_name(n)));
    return false;
  }
  out = std::stoull(s);
  return true;
}

inline bool decode(Sink& sink, const YAML::Node& n, const std::string& key, bool& out) {
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    sink.error(
        n, key,
        std::string("expected true or false, got ") + (n.IsScalar() ? "'" + n.Scalar() + "'" : kind_name(n)));
    return false;
  }
  out = v;
  return true;
}

inline bool decode(Sink& sink, const YAML::Node& n, const std::string& key, std::string& out) {
  if (!n.IsScalar()) {
    sink.error(n, key, std::string("expected a string, got ") + kind_name(n));
    return false;
  }
  out = n.Scalar();
  return true;
}

/// [x, y]
inline bool decode(Sink& sink, const YAML::Node& n, const std::string& key, Eigen::Vector2d& out) {
  if (!n.IsSequence() || n.size() != 2) {
    sink.error(n, key,
               std::string("expected a point [x, y], got ") + kind_name(n) +
                   (n.IsSequence() ? " of " + std::to_string(n.size()) + " items" : ""));
    return false;
  }
  double x = 0, y = 0;
  const bool ok_x = decode(sink, n[0], key + "[0]", x);  // both decoded: both errors reported
  const bool ok_y = decode(sink, n[1], key + "[1]", y);
  const bool ok = ok_x && ok_y;
  if (ok) out = {x, y};
  return ok;
}

/// [[x, y], ...]
inline bool decode(Sink& sink, const YAML::Node& n, const std::string& key,
                   std::vector<Eigen::Vector2d>& out) {
  if (!n.IsSequence()) {
    sink.error(n, key, std::string("expected a list of points, got ") + kind_name(n));
    return false;
  }
  std::vector<Eigen::Vector2d> pts;
  bool ok = true;
  for (std::size_t i = 0; i < n.size(); ++i) {
    Eigen::Vector2d p;
    if (decode(sink, n[i], key + "[" + std::to_string(i) + "]", p))
      pts.push_back(p);
    else
      ok = false;
  }
  if (ok) out = std::move(pts);
  return ok;
}

/// A mapping whose keys must all be consumed.
class MapReader {
 public:
  MapReader(Sink& sink, const YAML::Node& node, std::string path)
      : sink_(sink), node_(node), path_(std::move(path)) {
    ok_ = node_.IsMap();
    if (!ok_ && node_.IsDefined() && !node_.IsNull())
      sink_.error(node_, path_.empty() ? "(top level)" : path_,
                  std::string("expected a mapping, got ") + kind_name(node_));
    if (ok_) report_duplicates();
  }
  bool ok() const { return ok_; }
  const YAML::Node& node() const { return node_; }
  int line() const { return Sink::line_of(node_); }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  bool has(const std::string& k) const { return ok_ && node_[k].IsDefined(); }

  /// The raw child (marks it used). Undefined node if absent.
  YAML::Node child(const std::string& k) {
    used_.insert(k);
    if (!ok_) return YAML::Node(YAML::NodeType::Undefined);
    return node_[k];
  }

  /// Optional typed value; leaves `out` at its default when absent.
  template <class T>
  bool get(const std::string& k, T& out) {
    YAML::Node n = child(k);
    if (!n.IsDefined()) return false;
    return decode(sink_, n, key(k), out);
  }

  template <class T>
  bool require(const std::string& k, T& out) {
    if (!has(k)) {
      if (ok_) sink_.error(node_, key(k), "required key is missing");
      used_.insert(k);
      return false;
    }
    return get(k, out);
  }

  /// Optional enum key (pick_choice): a name not in `choices` is reported and leaves `out` unchanged.
  template <class E>
  bool get_choice(const std::string& k, E& out, Choices<E> choices) {
    std::string name, message;
    if (!get(k, name)) return false;
    if (pick_choice(name, choices, out, message)) return true;
    sink_.error(node_[k], key(k), message);
    return false;
  }

  /// Number with a range check: lo <= v (or lo < v when strict_lo), v <= hi.
  bool get_in(const std::string& k, double& out, double lo, double hi, bool strict_lo = false) {
    double v = out;
    if (!get(k, v)) return false;
    if ((strict_lo ? !(v > lo) : !(v >= lo)) || !(v <= hi)) {
      sink_.error(
          node_[k], key(k),
          "value " + fmt(v) + " is out of range " + (strict_lo ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + "]");
      return false;
    }
    out = v;
    return true;
  }
  bool get_in(const std::string& k, int& out, int lo, int hi) {
    int v = out;
    if (!get(k, v)) return false;
    if (v < lo || v > hi) {
      sink_.error(node_[k], key(k),
                  "value " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
      return false;
    }
    out = v;
    return true;
  }

  /// Report keys that were never read. Call once, after all reads.
  void finish() {
    if (!ok_) return;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.IsScalar() ? it->first.Scalar() : "?";
      if (!used_.count(k)) sink_.error(it->first, key(k), "unknown key" + suggest(k));
    }
  }

  static std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }

 private:
  /// yaml-cpp keeps both entries of `{a: 1, a: 2}` and lookups see only the first: reject them.
  void report_duplicates() {
    std::map<std::string, int> first_line;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (!it->first.IsScalar()) continue;
      const auto [pos, fresh] = first_line.emplace(it->first.Scalar(), Sink::line_of(it->first));
      if (!fresh)
        sink_.error(it->first, key(it->first.Scalar()),
                    "duplicate key (first given on line " + std::to_string(pos->second) + ")");
    }
  }
  std::string suggest(const std::string& k) const {
    // Closest used key by edit distance, to catch typos like `radious`.
    std::string best;
    std::size_t best_d = 3;
    for (const char* unit : {"_deg", "_m", "_s", "_hz", "_rad", "_mps"})  // `fov` for `fov_deg`
      if (used_.count(k + unit)) return " (did you mean '" + k + unit + "'?)";
    for (const auto& u : used_) {
      const std::size_t d = edit_distance(k, u);
      if (d < best_d) best_d = d, best = u;
    }
    return best.empty() ? "" : " (did you mean '" + best + "'?)";
  }
  static std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
      std::swap(prev, cur);
    }
    return prev[b.size()];
  }

  Sink& sink_;
  YAML::Node node_;
  std::string path_;
  bool ok_ = false;
  std::set<std::string> used_;
};

}  // namespace crowdsight::sim::detail
