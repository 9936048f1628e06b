#include <crowdsight/sim/atomic_file.hpp>

#include <signal.h>
#include <unistd.h>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace crowdsight::sim {

namespace {

std::string unique_suffix() {
  static std::atomic<unsigned> counter{0};
  return ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

// Open temporaries, readable from a signal handler: a slot holds a pointer to a TemporaryPath's own
// (live) path string, or null. Lock-free atomics of pointers are async-signal-safe.
constexpr int kSlots = 1024;
std::atomic<const char*> g_open[kSlots];
const char* g_program = "crowdsight";
std::atomic<const char*> g_note{nullptr};
std::atomic<int> g_deferred{0};   // 1: a signal only records itself in g_requested (the first one)
std::atomic<int> g_requested{0};  // the signal a deferred interrupt recorded
static_assert(std::atomic<const char*>::is_always_lock_free);
static_assert(std::atomic<int>::is_always_lock_free);

int register_temp(const char* path) {
  for (int i = 0; i < kSlots; ++i) {
    const char* expected = nullptr;
    if (g_open[i].compare_exchange_strong(expected, path)) return i;
  }
  return -1;  // table full: not covered by the handler
}

void unregister_temp(int slot) {
  if (slot >= 0) g_open[slot].store(nullptr);
}

void write_stderr(const char* s) {
  std::size_t n = std::strlen(s);  // async-signal-safe in glibc (POSIX 2024 lists it)
  while (n > 0) {
    const ssize_t w = ::write(STDERR_FILENO, s, n);
    if (w <= 0) return;
    s += w;
    n -= static_cast<std::size_t>(w);
  }
}

extern "C" void on_terminating_signal(int sig) {
  int none = 0;
  if (g_deferred.load() != 0 && g_requested.compare_exchange_strong(none, sig))
    return;  // stop at the next check
  for (int i = 0; i < kSlots; ++i)
    if (const char* p = g_open[i].exchange(nullptr)) ::unlink(p);
  write_stderr("\n");
  write_stderr(g_program);
  write_stderr(": interrupted; partial outputs removed\n");
  if (const char* note = g_note.load()) {
    write_stderr(g_program);
    write_stderr(": ");
    write_stderr(note);
    write_stderr("\n");
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

}  // namespace

TemporaryPath::TemporaryPath(std::string final_path, std::string tmp)
    : final_(std::move(final_path)), tmp_(std::move(tmp)) {
  slot_ = register_temp(tmp_.c_str());  // before the file exists: a signal can only over-clean
}

TemporaryPath::TemporaryPath(std::string final_path)
    : TemporaryPath(final_path, [&] {
        const std::filesystem::path p(final_path);
        return (p.parent_path() / (p.stem().string() + unique_suffix() + p.extension().string())).string();
      }()) {}

TemporaryPath::~TemporaryPath() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
  unregister_temp(slot_);
}

void TemporaryPath::commit() {
  if (std::rename(tmp_.c_str(), final_.c_str()) != 0)
    throw std::runtime_error(final_ + ": cannot rename temporary file: " + std::strerror(errno));
  committed_ = true;
  unregister_temp(slot_);  // after the rename: a signal in between finds no temporary to unlink
  slot_ = -1;
}

AtomicFile::AtomicFile(std::string path) : tmp_(path, path + unique_suffix()) {
  out_.open(tmp_.path(), std::ios::binary | std::ios::trunc);
  if (!out_)
    throw std::runtime_error(tmp_.final_path() + ": cannot open for writing: " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  out_.close();  // before ~TemporaryPath removes an uncommitted file
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) throw std::runtime_error(tmp_.final_path() + ": write failed");
  tmp_.commit();
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  f.commit();
}

void remove_temporaries_on_signal(const char* program) {
  g_program = program;
  struct sigaction sa {};
  sa.sa_handler = on_terminating_signal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, sig);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, nullptr);
}

void set_interrupt_note(const char* note) {
  g_note.store(note);
}

void defer_interrupts(bool on) {
  g_deferred.store(on ? 1 : 0);
}

int interrupt_requested() {
  return g_requested.load();
}

void finish_interrupted() {
  const int sig = g_requested.load() != 0 ? g_requested.load() : SIGINT;
  g_deferred.store(0);
  on_terminating_signal(sig);  // re-raises with the default action
  std::abort();                // not reached
}

int open_temporaries() {
  int n = 0;
  for (int i = 0; i < kSlots; ++i)
    if (g_open[i].load() != nullptr) ++n;
  return n;
}

}  // namespace crowdsight::sim
