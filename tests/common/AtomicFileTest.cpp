#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <thread>
#include <unistd.h>

#include "common/AtomicFile.hpp"
#include "common/Errors.hpp"
#include "common/TestFiles.hpp"

namespace helicoseir {
namespace {
namespace fs = std::filesystem;

using test::fresh_dir;
using test::read;

std::ptrdiff_t entries(const fs::path& dir) { return static_cast<std::ptrdiff_t>(test::names(dir).size()); }

// A character device like /dev/null (major 1, minor 3) or /dev/full (1, 7), made inside the test folder so
// that a writer that renames over its target cannot damage the real node; the real one without the right
// to make nodes (then no rename over /dev can succeed either).
fs::path char_device(const fs::path& dir, const std::string& name, unsigned minor) {
  const fs::path node = dir / name;
  if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, minor)) == 0) return node;
  return fs::path("/dev") / name;
}

TEST(AtomicFile, WritesContentAndLeavesNoTemporary) {
  const fs::path dir = fresh_dir("atomic");
  write_file_atomically(dir / "a.csv", "x,y\n1,2\n");
  EXPECT_EQ(read(dir / "a.csv"), "x,y\n1,2\n");
  EXPECT_EQ(entries(dir), 1);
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
  EXPECT_EQ(entries(dir), 1) << "temporary left behind";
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

TEST(AtomicFile, SymlinkIsWrittenThroughToItsTarget) {
  const fs::path dir = fresh_dir("symlink");
  fs::create_directories(dir / "real");
  write_file_atomically(dir / "real" / "data.csv", "old\n");
  fs::create_symlink("real/data.csv", dir / "link.csv");  // relative, resolved from the link's folder
  fs::create_symlink(dir / "link.csv", dir / "chain.csv");  // absolute, to another link
  write_file_atomically(dir / "chain.csv", "new\n");
  EXPECT_TRUE(fs::is_symlink(dir / "chain.csv"));
  EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
  EXPECT_EQ(read(dir / "real" / "data.csv"), "new\n");
  EXPECT_EQ(entries(dir / "real"), 1) << "temporary left beside the target";
  EXPECT_EQ(entries(dir), 3);
  fs::remove_all(dir);
}

TEST(AtomicFile, DanglingSymlinkCreatesItsTarget) {
  const fs::path dir = fresh_dir("dangling");
  fs::create_symlink("new.csv", dir / "link.csv");
  EXPECT_NO_THROW(ensure_writable_file(dir / "link.csv"));
  write_file_atomically(dir / "link.csv", "x\n");
  EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
  EXPECT_EQ(read(dir / "new.csv"), "x\n");
  fs::create_symlink("loop2", dir / "loop1");
  fs::create_symlink("loop1", dir / "loop2");
  EXPECT_THROW(write_file_atomically(dir / "loop1", "x"), InputError);
  EXPECT_THROW(ensure_writable_file(dir / "loop1"), InputError);
  fs::remove_all(dir);
}

TEST(AtomicFile, FifoIsWrittenDirectly) {
  const fs::path dir = fresh_dir("fifo");
  const fs::path fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NO_THROW(ensure_writable_file(fifo));
  std::string received;
  std::thread reader([&] { received = read(fifo); });
  write_file_atomically(fifo, "through the pipe\n");
  reader.join();
  EXPECT_EQ(received, "through the pipe\n");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(entries(dir), 1) << "a temporary was made for a FIFO";
  fs::remove_all(dir);
}

TEST(AtomicFile, CharacterDeviceIsWrittenDirectlyAndStaysADevice) {
  const fs::path dir = fresh_dir("device");
  const fs::path null = char_device(dir, "null", 3);
  EXPECT_NO_THROW(ensure_writable_file(null));
  write_file_atomically(null, "discarded\n");
  EXPECT_TRUE(fs::is_character_file(null));
  // A write error on a device (ENOSPC from /dev/full) is reported, not lost.
  const fs::path full = char_device(dir, "full", 7);
  EXPECT_THROW(write_file_atomically(full, std::string(1 << 16, 'x')), InputError);
  EXPECT_TRUE(fs::is_character_file(full));
  EXPECT_EQ(entries(dir), null.parent_path() == dir ? 2 : 0) << "a temporary was left";
  fs::remove_all(dir);
}

TEST(AtomicFile, StandardOutputIsWrittenInPlace) {
  // /dev/stdout links to /proc/self/fd/1: an open file, never replaced. Here fd 1 is redirected to a file.
  const fs::path dir = fresh_dir("stdout");
  const fs::path file = dir / "out.txt";
  EXPECT_EXIT(
      {
        if (!std::freopen(file.c_str(), "w", stdout)) std::_Exit(2);
        std::fputs("before\n", stdout);
        std::fflush(stdout);
        write_file_atomically("/dev/stdout", "shape\n");
        std::_Exit(0);
      },
      testing::ExitedWithCode(0), "");
  EXPECT_EQ(read(file), "before\nshape\n");
  EXPECT_EQ(entries(dir), 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, LongNamesGetAShortTemporary) {
  const fs::path dir = fresh_dir("long");
  const std::string longest(250, 'n');  // the file system allows 255 bytes
  EXPECT_NO_THROW(ensure_writable_file(dir / longest));
  EXPECT_TRUE(fs::is_empty(dir));
  write_file_atomically(dir / longest, "x\n");
  EXPECT_EQ(read(dir / longest), "x\n");
  EXPECT_EQ(entries(dir), 1);
  // A name the file system refuses is found before any work, by its real name.
  EXPECT_THROW(ensure_writable_file(dir / std::string(300, 'n')), InputError);
  fs::remove_all(dir);
}

TEST(AtomicFile, NonAsciiAndShellCharactersInNames) {
  const fs::path dir = fresh_dir("names");
  for (const std::string name : {"ch\xc3\xa2\xc3\xaene.csv", "a b'c\"d$e`f\\g.csv", "line\nbreak.csv", "-x.csv"}) {
    write_file_atomically(dir / name, name);
    EXPECT_EQ(read(dir / name), name);
  }
  EXPECT_EQ(entries(dir), 4);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace helicoseir
