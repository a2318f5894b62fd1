#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "common/AtomicFile.hpp"
#include "common/Errors.hpp"
#include "common/OutputRun.hpp"
#include "common/TestFiles.hpp"
#include "output/Figure.hpp"

namespace helicoseir::output {
namespace {
namespace fs = std::filesystem;

using test::read;

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

Figure line_figure() {
  return {"line", "set title 'a line'\nplot 'line.csv' using 1:2 with lines\n", {{"line.csv", "x,y\n0,0\n1,1\n"}}};
}

// Output folders whose names would run a command if they were pasted into a gnuplot script or a shell
// command: the command would create the file named by $HELICOSEIR_MARK.
const char* const kHostileFolders[] = {
    "q'; system 'touch \"$HELICOSEIR_MARK\"'; print '",  // closes a gnuplot string
    "nl\nsystem 'touch \"$HELICOSEIR_MARK\"'\n",        // a line break ends a gnuplot command
    "sh'; touch \"$HELICOSEIR_MARK\"; '",               // closes a shell string
    "dollar $(touch \"$HELICOSEIR_MARK\")",
    "back `touch \"$HELICOSEIR_MARK\"` tick",
    "dq\"; touch \"$HELICOSEIR_MARK\"; \"",
    "back\\slash\\",
    "ch\xc3\xa2\xc3\xaene \xe6\x97\x8b",
    "-dash",
};

class HostileFolder : public testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    root_ = test::fresh_dir("figure");
    mark_ = root_ / "command-ran";
    ::setenv("HELICOSEIR_MARK", mark_.c_str(), 1);
    dir_ = root_ / GetParam();
    ensure_writable_directory(dir_);
  }
  void TearDown() override {
    ::unsetenv("HELICOSEIR_MARK");
    fs::remove_all(root_);
  }
  void expect_figure_and_no_command(bool drawn) {
    EXPECT_FALSE(fs::exists(mark_)) << "the folder name ran a command";
    EXPECT_EQ(read(dir_ / "line.csv"), "x,y\n0,0\n1,1\n");
    EXPECT_NE(read(dir_ / "line.gp").find("plot 'line.csv'"), std::string::npos);
    std::size_t entries = 0;
    for (const auto& e : fs::directory_iterator(dir_)) entries += e.path().filename().string().front() != '.';
    if (!gnuplot_available()) {
      EXPECT_FALSE(drawn);
      EXPECT_EQ(entries, 2u);
      return;
    }
    EXPECT_TRUE(drawn);
    EXPECT_EQ(read(dir_ / "line.png").substr(0, 4), "\x89PNG");
    EXPECT_NE(read(dir_ / "line.svg").find("</svg>"), std::string::npos);
    EXPECT_EQ(read(dir_ / "line.pdf").substr(0, 5), "%PDF-");
    EXPECT_EQ(entries, 5u) << "scratch folder or temporaries left";
  }

  fs::path root_, mark_, dir_;
};

TEST_P(HostileFolder, RendersWithoutRunningAnything) {
  expect_figure_and_no_command(render(dir_, line_figure()));
}

TEST_P(HostileFolder, RendersInsideARunFromTheWaitingFiles) {
  bool drawn = false;
  {
    OutputRun run(dir_);
    drawn = render(dir_, line_figure());
    EXPECT_FALSE(fs::exists(dir_ / "line.csv")) << "renamed before the run's commit";
    run.commit();
  }
  expect_figure_and_no_command(drawn);
}

INSTANTIATE_TEST_SUITE_P(Names, HostileFolder, testing::ValuesIn(kHostileFolders));

TEST(Figure, NameThatGnuplotCannotLoadIsRefusedBeforeWriting) {
  const fs::path dir = test::fresh_dir("figure-name");
  Figure f = line_figure();
  f.name = "line\nsystem 'true'";
  EXPECT_THROW(render(dir, f), InputError);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace helicoseir::output
