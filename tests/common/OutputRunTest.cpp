#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <optional>
#include <unistd.h>

#include "common/AtomicFile.hpp"
#include "common/Errors.hpp"
#include "common/OutputRun.hpp"
#include "common/TestFiles.hpp"

namespace helicoseir {
namespace {
namespace fs = std::filesystem;

using test::fresh_dir;
using test::names;
using test::read;

const std::vector<std::string> kPrevious{"a.csv", "b.csv"};

fs::path previous_run(const std::string& name) {
  const fs::path dir = fresh_dir(name);
  for (const auto& n : kPrevious) write_file_atomically(dir / n, "old " + n);
  return dir;
}

void expect_previous_run(const fs::path& dir) {
  EXPECT_EQ(names(dir), kPrevious) << "temporaries, the lock or new files left";
  for (const auto& n : kPrevious) EXPECT_EQ(read(dir / n), "old " + n);
}

TEST(OutputRun, RenamesNothingBeforeCommitThenEverything) {
  const fs::path dir = previous_run("commit");
  OutputRun run(dir);
  write_file_atomically(dir / "a.csv", "new a.csv");
  write_file_atomically(dir / "b.csv", "new b.csv");
  write_file_atomically(dir / "c.csv", "new c.csv");
  EXPECT_EQ(read(dir / "a.csv"), "old a.csv") << "renamed before the commit";
  EXPECT_FALSE(fs::exists(dir / "c.csv"));
  EXPECT_EQ(read(current_content(dir / "a.csv")), "new a.csv");
  run.commit();
  for (const std::string n : {"a.csv", "b.csv", "c.csv"}) EXPECT_EQ(read(dir / n), "new " + n);
  write_file_atomically(dir / "d.csv", "after");  // after the commit: at once
  EXPECT_EQ(read(dir / "d.csv"), "after");
  EXPECT_TRUE(fs::exists(dir / ".helicoseir.lock")) << "the folder is locked until the run ends";
  fs::remove_all(dir);
}

TEST(OutputRun, ExceptionBeforeCommitKeepsThePreviousRun) {
  const fs::path dir = previous_run("throw");
  try {
    OutputRun run(dir);
    write_file_atomically(dir / "a.csv", "new");
    write_file_atomically(dir / "c.csv", "new");
    throw ConvergenceError("the computation failed");
  } catch (const ConvergenceError&) {
  }
  expect_previous_run(dir);
  fs::remove_all(dir);
}

TEST(OutputRun, SecondRunIntoTheFolderIsRefusedAndNamesIt) {
  const fs::path dir = fresh_dir("lock");
  const fs::path other = fresh_dir("other");
  {
    OutputRun first(dir);
    try {
      FolderLock second(dir);  // another open file description: excluded as another process would be
      ADD_FAILURE() << "the second lock was granted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("another helicoseir run"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(FolderLock{other});
  }
  EXPECT_TRUE(fs::is_empty(dir)) << "the lock file stays after the run";
  EXPECT_NO_THROW(FolderLock{dir}) << "not released at the end of the run";
  fs::remove_all(dir);
  fs::remove_all(other);
}

TEST(OutputRun, NestedRunLeavesTheRenamesToTheOuterOne) {
  const fs::path dir = previous_run("nested");
  const fs::path stage = dir / "stage";
  fs::create_directories(stage);
  {
    OutputRun outer(dir);
    {
      OutputRun inner(stage);
      write_file_atomically(stage / "s.csv", "stage");
      inner.commit();
    }
    EXPECT_FALSE(fs::exists(stage / "s.csv")) << "renamed by the nested run";
    EXPECT_THROW(FolderLock{stage}, InputError) << "the stage's lock ends with the outer run";
    write_file_atomically(dir / "a.csv", "new a.csv");
    outer.commit();
  }
  EXPECT_EQ(read(stage / "s.csv"), "stage");
  EXPECT_EQ(read(dir / "a.csv"), "new a.csv");
  EXPECT_EQ(names(stage), std::vector<std::string>{"s.csv"});
  fs::remove_all(dir);
}

// A signal during a run (after some files are complete, while another is half written) removes every
// temporary and the lock, renames nothing, and ends the process by that signal.
class SignalDuringRun : public testing::TestWithParam<int> {};

// In a child process: writes a.csv and c.csv, then b.csv up to half and raises the signal there.
void interrupted_writes(const fs::path& dir, int sig, bool in_run) {
  std::signal(sig, SIG_DFL);  // as a foreground command starts, even if this test runs where it is ignored
  std::optional<OutputRun> run;
  if (in_run) run.emplace(dir);
  write_file_atomically(dir / "a.csv", "new");
  write_file_atomically(dir / "c.csv", "new");
  write_file_atomically(dir / "b.csv", [&](std::ostream& out) {
    out << "half";
    out.flush();
    std::raise(sig);
  });
  std::_Exit(0);
}

TEST_P(SignalDuringRun, RemovesTemporariesAndKeepsThePreviousFiles) {
  const fs::path dir = previous_run("signal" + std::to_string(GetParam()));
  EXPECT_EXIT(interrupted_writes(dir, GetParam(), true), testing::KilledBySignal(GetParam()), "");
  expect_previous_run(dir);
  fs::remove_all(dir);
}

TEST_P(SignalDuringRun, OutsideARunRemovesTheHalfFile) {
  const fs::path dir = previous_run("plain" + std::to_string(GetParam()));
  EXPECT_EXIT(interrupted_writes(dir, GetParam(), false), testing::KilledBySignal(GetParam()), "");
  EXPECT_EQ(read(dir / "b.csv"), "old b.csv");
  EXPECT_EQ(names(dir), (std::vector<std::string>{"a.csv", "b.csv", "c.csv"})) << "a temporary was left";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(InterruptTerminateHangUpQuit, SignalDuringRun,
                         testing::Values(SIGINT, SIGTERM, SIGHUP, SIGQUIT));

TEST(OutputRun, IgnoredSignalStaysIgnored) {
  // nohup ignores SIGHUP: the run must not turn it into a fatal signal.
  const fs::path dir = previous_run("nohup");
  EXPECT_EXIT(
      {
        std::signal(SIGHUP, SIG_IGN);
        OutputRun run(dir);
        write_file_atomically(dir / "a.csv", "new a.csv");
        std::raise(SIGHUP);
        run.commit();
        std::_Exit(read(dir / "a.csv") == "new a.csv" ? 0 : 1);
      },
      testing::ExitedWithCode(0), "");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace helicoseir
