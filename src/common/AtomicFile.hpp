#pragma once
// Output files appear whole or not at all: content goes to a temporary name beside the target and is renamed
// over it only once it is complete, so an interrupted run never leaves a half file. While an OutputRun is
// active (common/OutputRun.hpp), the renames wait for the run's commit().
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "common/OutputRun.hpp"
#include "common/TrackedFile.hpp"

namespace helicoseir {

// Where the content for `target` is written. A symlink is followed to its final target, and the temporary
// (`.NAME.tmp.PID.N`, or a hash for NAME when it is long) goes beside that. A FIFO, a device or an open file
// named through /proc (/dev/stdout, /dev/fd/N) is written directly: renaming would replace the node instead
// of writing into it. Throws InputError when the target is a folder or no temporary can be created there.
class StagedFile {
 public:
  explicit StagedFile(const std::filesystem::path& target);
  const std::filesystem::path& path() const;  // where to write: the temporary, or the target when direct
  bool direct() const { return !temporary_; }
  // When the target names a descriptor of this process (/dev/stdout, /dev/fd/N): that descriptor, else -1.
  int descriptor() const { return descriptor_; }
  // Puts the content in place: renames now, or hands the temporary to the active OutputRun.
  void commit();

 private:
  std::filesystem::path target_;  // with symlinks resolved
  int descriptor_ = -1;
  std::optional<TrackedFile> temporary_;
};

// Writes `path` through `fill`; throws InputError when it cannot be written (folder not writable, disk full).
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& fill);
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// Where the current content of `path` is: the temporary waiting in the active OutputRun, else the file itself.
std::filesystem::path current_content(const std::filesystem::path& path);
// A fresh hidden name beside `path` (`.NAME.tmp.PID.N`), for temporaries and scratch folders.
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

// Creates `dir` if needed and proves it writable before any work starts.
void ensure_writable_directory(const std::filesystem::path& dir);
// Proves before any work starts that `path` can be written: not a folder, in an existing writable folder,
// a name the file system accepts (created and removed again when it does not exist yet).
void ensure_writable_file(const std::filesystem::path& path);

}  // namespace helicoseir
