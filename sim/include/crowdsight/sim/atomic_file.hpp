// Output files appear whole or not at all: write to a temporary sibling, flush, then rename.
// A program that calls remove_temporaries_on_signal() also removes the temporaries still open when
// SIGINT, SIGTERM or SIGHUP ends it, so an interrupted command leaves no partial file behind.
#pragma once

#include <fstream>
#include <string>

namespace crowdsight::sim {

/// A temporary sibling of `final_path` for an output written by another library (a video writer):
/// `dir/stem.ext` -> `dir/stem.tmp.<pid>.<n>.ext`, the extension kept last for writers that pick a
/// format by it. Removed on destruction, or by the signal handler, unless commit() renamed it.
class TemporaryPath {
 public:
  explicit TemporaryPath(std::string final_path);
  ~TemporaryPath();
  TemporaryPath(const TemporaryPath&) = delete;
  TemporaryPath& operator=(const TemporaryPath&) = delete;

  const std::string& path() const { return tmp_; }
  const std::string& final_path() const { return final_; }
  /// Rename onto the final path. Throws std::runtime_error on failure.
  void commit();

 private:
  friend class AtomicFile;
  TemporaryPath(std::string final_path, std::string tmp);
  std::string final_, tmp_;
  int slot_ = -1;  // in the signal handler's table, or -1
  bool committed_ = false;
};

class AtomicFile {
 public:
  /// Opens `path.tmp.<pid>.<n>`, a temporary sibling of `path`. Throws std::runtime_error if it cannot.
  explicit AtomicFile(std::string path);
  /// Removes the temporary file unless commit() succeeded.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  /// Flush, close and rename onto the final path. Throws std::runtime_error on failure.
  void commit();

 private:
  TemporaryPath tmp_;
  std::ofstream out_;
};

/// Write `content` to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& content);

/// Install handlers for SIGINT, SIGTERM and SIGHUP that unlink every temporary still open (a fixed
/// table of paths, read async-signal-safely), print `PROGRAM: interrupted; partial outputs removed` on
/// stderr and re-raise the signal with its default action, so the exit status stays 128 + signal. Call
/// once from main(); `program` must outlive the process. Temporaries beyond the table's 1024 slots are
/// not covered (a batch's resume removes those of dead processes).
void remove_temporaries_on_signal(const char* program);

/// A line the handler prints after its own (`rerun the same command to resume`); null for none.
/// `note` must outlive the process (a string literal).
void set_interrupt_note(const char* note);

/// Deferred interrupts, for a command that writes many outputs it can only publish together (predict's
/// costmaps): while on, the first SIGINT, SIGTERM or SIGHUP only records itself (interrupt_requested()) and
/// the command stops at its next check, removes what it staged and calls finish_interrupted(); a second one
/// acts at once, as without deferral. Needs remove_temporaries_on_signal().
void defer_interrupts(bool on);
/// The signal a deferred interrupt recorded, 0 for none.
int interrupt_requested();
/// Ends the process as the recorded signal would have without deferral: unlinks the open temporaries,
/// prints the `interrupted` line and the note, and re-raises it (exit status 128 + signal; SIGINT if none
/// was recorded).
[[noreturn]] void finish_interrupted();

/// How many temporaries are open now (for tests).
int open_temporaries();

}  // namespace crowdsight::sim
