#include "common/OutputRun.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "common/Errors.hpp"

namespace helicoseir {
namespace fs = std::filesystem;

namespace {

constexpr const char* kLockName = ".helicoseir.lock";

OutputRun* g_active = nullptr;

// Whether `fd` is still the file at `path`: the run that held the lock before may have removed it after we
// opened it, and a lock on the removed file would exclude nobody.
bool is_file_at(int fd, const fs::path& path) {
  struct stat open_file {}, named {};
  return ::fstat(fd, &open_file) == 0 && ::stat(path.c_str(), &named) == 0 && open_file.st_dev == named.st_dev &&
         open_file.st_ino == named.st_ino;
}

}  // namespace

FolderLock::FolderLock(const fs::path& dir) {
  // The lock file is tracked only once it is ours: a signal before that is held back, or it would find the
  // file created and not tracked, and leave it behind.
  const SignalHold hold;
  const fs::path path = dir / kLockName;
  for (;;) {
    // Close-on-exec: gnuplot children must not hold the lock after the run.
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError("--out '" + dir.string() + "': cannot create its lock file: " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd_);
      if (error == EWOULDBLOCK) {
        throw InputError("--out '" + dir.string() + "' is in use by another helicoseir run (it holds " +
                         path.string() + "); wait for it to finish or choose another folder");
      }
      throw InputError("--out '" + dir.string() + "': cannot lock " + path.string() + ": " + std::strerror(error));
    }
    if (is_file_at(fd_, path)) break;
    ::close(fd_);
  }
  file_.emplace(path);
}

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(other.fd_), file_(std::move(other.file_)) {
  other.fd_ = -1;
  other.file_.reset();
}

FolderLock::~FolderLock() {
  file_.reset();  // unlinked before the lock is released
  if (fd_ >= 0) ::close(fd_);
}

OutputRun::OutputRun(const fs::path& dir) : outer_(g_active) {
  locks_.emplace_back(dir);
  if (!outer_) g_active = this;
}

OutputRun::~OutputRun() {
  if (g_active == this) g_active = nullptr;
  if (!outer_) return;  // waiting_ and locks_ go: the temporaries are removed, the folders unlocked
  for (FolderLock& lock : locks_) outer_->locks_.push_back(std::move(lock));
}

void OutputRun::commit() {
  if (g_active != this) return;  // a nested run: the outer one renames everything
  const SignalHold hold;
  for (auto& [temporary, target] : waiting_) temporary.rename_to(target);
  waiting_.clear();
  g_active = nullptr;
}

OutputRun* OutputRun::active() { return g_active; }

void OutputRun::defer(TrackedFile temporary, fs::path target) {
  waiting_.emplace_back(std::move(temporary), std::move(target));
}

const fs::path* OutputRun::waiting_content(const fs::path& target) const {
  for (auto it = waiting_.rbegin(); it != waiting_.rend(); ++it) {  // the latest write of the target counts
    if (it->second == target) return &it->first.path();
  }
  return nullptr;
}

}  // namespace helicoseir
