#pragma once
// One command's set of output files, consistent as a whole. While a run is active, every completed file
// waits as a temporary beside its target, and commit() renames them all at once with signals held back: the
// folder shows every file of the previous run or every file of this one, never a mix. An exception or a
// signal before commit() removes the temporaries and renames nothing.
//
// The run locks its folder (flock on `.helicoseir.lock`, removed at the end): a second run into the same
// folder fails at once with InputError instead of interleaving its files. A run opened while another is
// active (the stages of `reproduce`) keeps its lock until the outer run ends and leaves the renames to it.
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "common/TrackedFile.hpp"

namespace helicoseir {

// An exclusive lock on an output folder for the life of the object.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&&) = delete;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
  std::optional<TrackedFile> file_;  // removed while still locked, so no other run locks a stale file
};

class OutputRun {
 public:
  explicit OutputRun(const std::filesystem::path& dir);
  ~OutputRun();
  OutputRun(const OutputRun&) = delete;
  OutputRun& operator=(const OutputRun&) = delete;
  // Renames every waiting file over its target; later writes are renamed at once (the lock is kept).
  void commit();

  // The outermost active run, which collects the completed files, or null.
  static OutputRun* active();
  // Called by StagedFile::commit(): `temporary` is renamed over `target` at commit().
  void defer(TrackedFile temporary, std::filesystem::path target);
  // The temporary that will become `target` at commit(), or null when none waits for it.
  const std::filesystem::path* waiting_content(const std::filesystem::path& target) const;

 private:
  OutputRun* outer_;
  std::vector<FolderLock> locks_;
  std::vector<std::pair<TrackedFile, std::filesystem::path>> waiting_;
};

}  // namespace helicoseir
