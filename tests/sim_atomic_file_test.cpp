// Outputs appear whole or not at all (sim/atomic_file.hpp): the temporary names, commit and discard,
// and the signal handler that removes the temporaries an interrupted process still has open.
#include <crowdsight/sim/atomic_file.hpp>

#include <gtest/gtest.h>

#include "cli_util.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
namespace cs = crowdsight::sim;

namespace {

fs::path fresh_dir(const std::string& name) {
  return crowdsight::test::temp_dir("atomic_" + name);
}

std::vector<std::string> names(const fs::path& d) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(d)) out.push_back(e.path().filename().string());
  return out;
}

TEST(AtomicFile, CommitRenamesAndAnUncommittedFileLeavesNothing) {
  const fs::path d = fresh_dir("commit");
  const int before = cs::open_temporaries();
  {
    cs::AtomicFile f((d / "a.csv").string());
    f.stream() << "x\n";
    EXPECT_EQ(cs::open_temporaries(), before + 1);
    ASSERT_EQ(names(d).size(), 1u);
    EXPECT_EQ(names(d)[0].rfind("a.csv.tmp." + std::to_string(::getpid()) + ".", 0), 0u) << names(d)[0];
    f.commit();
    EXPECT_EQ(cs::open_temporaries(), before);
  }
  EXPECT_EQ(names(d), std::vector<std::string>{"a.csv"});
  {
    cs::AtomicFile g((d / "b.csv").string());
    g.stream() << "half";
  }  // no commit: discarded
  EXPECT_EQ(names(d), std::vector<std::string>{"a.csv"});
  EXPECT_EQ(cs::open_temporaries(), before);
}

TEST(TemporaryPath, KeepsTheExtensionLastAndRenamesOnCommit) {
  const fs::path d = fresh_dir("tmppath");
  {
    cs::TemporaryPath t((d / "episode.mp4").string());
    const std::string name = fs::path(t.path()).filename().string();
    EXPECT_EQ(name.rfind("episode.tmp." + std::to_string(::getpid()) + ".", 0), 0u) << name;
    EXPECT_EQ(fs::path(t.path()).extension(), ".mp4");
    std::ofstream(t.path()) << "video";
    t.commit();
  }
  EXPECT_EQ(names(d), std::vector<std::string>{"episode.mp4"});
  {
    cs::TemporaryPath t((d / "other.avi").string());
    std::ofstream(t.path()) << "video";
  }
  EXPECT_EQ(names(d), std::vector<std::string>{"episode.mp4"});
}

/// The signal that ended a forked child running `body` with the handlers installed (0: it exited).
int child_killed_by(const std::function<void()>& body) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    cs::remove_temporaries_on_signal("atomic_file_test");
    body();
    ::_exit(0);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1;
  return WIFSIGNALED(status) ? WTERMSIG(status) : 0;
}

// A child process with open temporaries (one committed file beside them) is interrupted: it dies of the
// signal (exit status 128 + signal to a shell), and only the committed file is left.
void expect_signal_removes_temporaries(int sig) {
  const fs::path d = fresh_dir("signal_" + std::to_string(sig));
  EXPECT_EQ(child_killed_by([&] {
              cs::write_file_atomic((d / "done.csv").string(), "whole\n");
              cs::AtomicFile a((d / "people.csv").string());
              a.stream() << "partial" << std::flush;
              cs::TemporaryPath v((d / "episode.mp4").string());
              std::ofstream(v.path()) << "partial video";
              ::raise(sig);
            }),
            sig);
  EXPECT_EQ(names(d), std::vector<std::string>{"done.csv"});
}

TEST(AtomicFile, InterruptRemovesTheOpenTemporaries) {
  expect_signal_removes_temporaries(SIGINT);
  expect_signal_removes_temporaries(SIGTERM);
}

// Deferred: the first signal is only recorded (the child goes on, commits a file, and then ends itself as
// the signal would have); a second one acts at once.
TEST(AtomicFile, DeferredInterruptIsRecordedThenFinishedAsTheSignal) {
  const fs::path d = fresh_dir("deferred");
  EXPECT_EQ(child_killed_by([&] {
              cs::defer_interrupts(true);
              cs::AtomicFile a((d / "staged.csv").string());
              a.stream() << "partial" << std::flush;
              ::raise(SIGTERM);  // recorded only: still running
              if (cs::interrupt_requested() != SIGTERM) ::_exit(3);
              cs::write_file_atomic((d / "after.csv").string(), "written after the signal\n");
              cs::finish_interrupted();  // unlinks staged.csv's temporary, dies of SIGTERM
            }),
            SIGTERM);
  EXPECT_EQ(names(d), std::vector<std::string>{"after.csv"});

  const fs::path d2 = fresh_dir("deferred_twice");
  EXPECT_EQ(child_killed_by([&] {
              cs::defer_interrupts(true);
              cs::AtomicFile a((d2 / "staged.csv").string());
              a.stream() << "partial" << std::flush;
              ::raise(SIGINT);  // recorded
              ::raise(SIGINT);  // acts: removes the temporary and dies
            }),
            SIGINT);
  EXPECT_TRUE(names(d2).empty());
}

}  // namespace
