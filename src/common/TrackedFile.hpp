#pragma once
// Files that must not outlive an interrupted run: the temporaries of unfinished outputs and the lock of the
// output folder. A signal (SIGINT, SIGTERM, SIGHUP, SIGQUIT) removes every tracked file, then ends the
// process by the same signal (Ctrl-C: exit 130), so the previous versions of the targets stay as they were.
#include <csignal>
#include <filesystem>

namespace helicoseir {

// Owns one file (or a folder, emptied first by its owner) on disk: removed on destruction or by a signal,
// unless rename_to() moved it into place.
class TrackedFile {
 public:
  explicit TrackedFile(std::filesystem::path path);
  ~TrackedFile();
  TrackedFile(TrackedFile&& other) noexcept;
  TrackedFile& operator=(TrackedFile&&) = delete;
  TrackedFile(const TrackedFile&) = delete;
  TrackedFile& operator=(const TrackedFile&) = delete;
  const std::filesystem::path& path() const { return path_; }
  // Renames the file over `target` and stops tracking it; throws InputError when the rename fails.
  void rename_to(const std::filesystem::path& target);
  // Stops tracking without removing the file.
  void disown();

 private:
  std::filesystem::path path_;
  int slot_ = -1;  // the signal handler's record of this file; -1 once renamed, removed or moved from
};

// Holds back the signals above for its lifetime, so that a group of renames happens completely or, when the
// signal came first, not at all; a signal that arrived meanwhile is delivered at the end.
class SignalHold {
 public:
  SignalHold();
  ~SignalHold();
  SignalHold(const SignalHold&) = delete;
  SignalHold& operator=(const SignalHold&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace helicoseir
