#pragma once
// Output files appear whole or not at all: content goes to a temporary name in the target folder and is
// renamed over the target only once it is complete, so an interrupted run never leaves a half file.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace helicoseir {

// A temporary sibling of `target` (same folder, so the rename is atomic). It is removed on destruction or
// Ctrl-C unless commit() renamed it over the target.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::filesystem::path& target);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::filesystem::path& path() const { return path_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path path_;
  bool committed_ = false;
  int slot_ = -1;  // the signal handler's record of this file
};

// Writes `path` through `fill`; throws InputError when the folder is not writable.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& fill);
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// Creates `dir` if needed and proves it writable before any work starts.
void ensure_writable_directory(const std::filesystem::path& dir);
// Proves before any work starts that `path` can be written: not a folder, in an existing writable folder.
void ensure_writable_file(const std::filesystem::path& path);

}  // namespace helicoseir
