// Output files appear whole or not at all: write to `path.tmp.<pid>`, flush, then rename.
#pragma once

#include <fstream>
#include <string>

namespace crowdsight::sim {

class AtomicFile {
 public:
  /// Opens a temporary sibling of `path`. Throws std::runtime_error if it cannot.
  explicit AtomicFile(std::string path);
  /// Removes the temporary file unless commit() succeeded.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  /// Flush, close and rename onto the final path. Throws std::runtime_error on failure.
  void commit();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Write `content` to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace crowdsight::sim
