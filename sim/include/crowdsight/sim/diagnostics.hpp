// Input problems: every message names the file, the line and the key.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace crowdsight::sim {

/// One problem found in an input file. Renders as `file:line: key: message`.
struct Diagnostic {
  std::string file;
  int line = 0;  ///< 1-based; 0 = whole file
  std::string key;
  std::string message;
  std::string str() const;
};

/// Thrown for bad input (exit code 2 in the CLI). Carries every problem found, not just the first.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  explicit InputError(Diagnostic diagnostic);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace crowdsight::sim
