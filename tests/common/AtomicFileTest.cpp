#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/AtomicFile.hpp"
#include "common/Errors.hpp"

namespace helicoseir {
namespace {
namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("helicoseir-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(AtomicFile, WritesContentAndLeavesNoTemporary) {
  const fs::path dir = fresh_dir("atomic");
  write_file_atomically(dir / "a.csv", "x,y\n1,2\n");
  EXPECT_EQ(read(dir / "a.csv"), "x,y\n1,2\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, FailureKeepsThePreviousFile) {
  const fs::path dir = fresh_dir("keep");
  write_file_atomically(dir / "a.csv", "old\n");
  EXPECT_THROW(write_file_atomically(dir / "a.csv",
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw std::runtime_error("interrupted");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read(dir / "a.csv"), "old\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "temporary left behind";
  fs::remove_all(dir);
}

TEST(AtomicFile, UnwritableFolderIsAnInputError) {
  EXPECT_THROW(write_file_atomically("/proc/helicoseir-no/a.csv", "x"), InputError);
  EXPECT_THROW(ensure_writable_directory("/proc/helicoseir-no"), InputError);
}

TEST(AtomicFile, WritableFileIsCheckedWithoutCreatingIt) {
  const fs::path dir = fresh_dir("probe");
  EXPECT_NO_THROW(ensure_writable_file(dir / "a.csv"));
  EXPECT_TRUE(fs::is_empty(dir)) << "the probe left a file";
  EXPECT_THROW(ensure_writable_file(dir), InputError);                  // a folder, not a file
  EXPECT_THROW(ensure_writable_file(dir / "none" / "a.csv"), InputError);  // the folder does not exist
  EXPECT_THROW(ensure_writable_file("/proc/a.csv"), InputError);         // the folder is not writable
  fs::remove_all(dir);
}

}  // namespace
}  // namespace helicoseir
