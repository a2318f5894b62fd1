#include "common/AtomicFile.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <system_error>
#include <unistd.h>

#include "common/Errors.hpp"
#include "common/OutputRun.hpp"

namespace helicoseir {
namespace fs = std::filesystem;

namespace {

// File names are at most 255 bytes on common file systems: a longer NAME is replaced by its hash, so the
// temporary of any valid name is valid too. PID.N makes it unique.
constexpr std::size_t kLongestKeptName = 64;
constexpr int kMostSymlinks = 40;  // as the kernel's ELOOP limit

}  // namespace

fs::path temporary_sibling(const fs::path& target) {
  static std::atomic<unsigned long> counter{0};
  std::string name = target.filename().string();
  if (name.size() > kLongestKeptName) {
    std::ostringstream hash;
    hash << std::hex << std::hash<std::string>{}(name);
    name = hash.str();
  }
  return target.parent_path() /
         ("." + name + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++));
}

namespace {

bool names_open_file(const fs::path& path) { return path.string().starts_with("/proc/"); }

// The descriptor of this process that `path` names (/dev/stdout, /dev/fd/N, /proc/self/fd/N), or -1.
// Written through that descriptor, the content lands where the process's own output goes, in order;
// opened anew, it would start at offset 0 of a redirected file and overwrite what was printed.
int own_descriptor(const fs::path& path) {
  const std::string p = path.string();
  if (p == "/dev/stdout") return 1;
  if (p == "/dev/stderr") return 2;
  for (const std::string prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    if (!p.starts_with(prefix)) continue;
    const std::string digits = p.substr(prefix.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoi(digits);
  }
  return -1;
}

struct Destination {
  fs::path path;
  bool direct;          // written in place, without temporary and rename
  int descriptor = -1;  // an open descriptor of this process to write through
};

// Follows the chain of symlinks (also a dangling one: the file is created at its end, as the shell's `>`
// would). A link into /proc stands for an open file of the process (/dev/stdout), not a place to rename to.
Destination destination_of(const fs::path& path) {
  fs::path p = path;
  for (int hops = 0;; ++hops) {
    if (const int fd = own_descriptor(p); fd >= 0) return {path, true, fd};
    if (names_open_file(p)) return {path, true};
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) break;
    if (hops == kMostSymlinks) throw InputError("cannot write '" + path.string() + "': too many symbolic links");
    const fs::path link = fs::read_symlink(p, ec);
    if (ec) throw InputError("cannot write '" + path.string() + "': " + ec.message());
    p = link.is_absolute() ? link : p.parent_path() / link;
  }
  std::error_code ec;
  const fs::file_status status = fs::status(p, ec);
  if (fs::is_directory(status)) throw InputError("cannot write '" + path.string() + "': it is a folder");
  return {p, fs::exists(status) && !fs::is_regular_file(status)};
}

fs::path folder_of(const fs::path& path) { return path.parent_path().empty() ? fs::path(".") : path.parent_path(); }

// Creates `path` exclusively (never through a link planted at that name); returns 0 or the errno.
int create_new_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  ::close(fd);
  return 0;
}

// A new file at `path` for the output named `named`, removed with the returned object unless renamed.
// Tracked before it exists: a signal is delivered as open() returns, and must find the file registered.
TrackedFile new_tracked_file(const fs::path& path, const fs::path& named) {
  TrackedFile file(path);
  if (const int error = create_new_file(path)) {
    file.disown();  // not ours to remove: it did not come into being, or someone else made it
    throw InputError("cannot write '" + named.string() + "' in the folder '" + folder_of(path).string() +
                     "': " + std::strerror(error));
  }
  return file;
}

}  // namespace

StagedFile::StagedFile(const fs::path& target) {
  const Destination d = destination_of(target);
  target_ = d.path;
  descriptor_ = d.descriptor;
  if (d.direct) return;
  temporary_.emplace(new_tracked_file(temporary_sibling(target_), target));
}

const fs::path& StagedFile::path() const { return temporary_ ? temporary_->path() : target_; }

void StagedFile::commit() {
  if (!temporary_) return;
  if (OutputRun* run = OutputRun::active()) {
    run->defer(std::move(*temporary_), target_);
  } else {
    temporary_->rename_to(target_);
  }
  temporary_.reset();
}

fs::path current_content(const fs::path& path) {
  const Destination d = destination_of(path);
  const OutputRun* run = OutputRun::active();
  const fs::path* waiting = run ? run->waiting_content(d.path) : nullptr;
  return waiting ? *waiting : d.path;
}

namespace {

// A device, a pipe or an open file of the process takes the bytes as they come: there is nothing to replace.
void write_in_place(const StagedFile& file, const fs::path& named, const std::string& content) {
  std::cout.flush();  // what the process printed before comes first when the target is its stdout
  std::fflush(nullptr);
  const bool own = file.descriptor() >= 0;
  const int fd = own ? file.descriptor() : ::open(file.path().c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw InputError("cannot write '" + named.string() + "': " + std::strerror(errno));
  int error = 0;
  for (std::size_t done = 0; done < content.size() && error == 0;) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n >= 0) done += static_cast<std::size_t>(n);
    else if (errno != EINTR) error = errno;
  }
  if (!own && ::close(fd) != 0 && error == 0) error = errno;
  if (error) throw InputError("writing '" + named.string() + "' failed: " + std::strerror(error));
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& fill) {
  StagedFile file(path);
  if (file.direct()) {
    std::ostringstream content;
    fill(content);
    write_in_place(file, path, content.str());
    return;
  }
  {
    std::ofstream out(file.path(), std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write '" + path.string() + "': " + std::strerror(errno));
    fill(out);
    out.flush();
    if (!out) throw InputError("writing '" + path.string() + "' failed (disk full?)");
  }
  file.commit();
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  write_file_atomically(path, [&](std::ostream& out) { out << content; });
}

void ensure_writable_directory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError("--out '" + dir.string() + "' is not a folder that can be created: " + ec.message());
  }
  // Creating a file is the proof: permission bits do not tell (root, read-only mounts, /proc).
  try {
    new_tracked_file(temporary_sibling(dir / "write-probe"), dir);
  } catch (const InputError& e) {
    throw InputError("--out '" + dir.string() + "' is not writable: " + e.what());
  }
}

void ensure_writable_file(const fs::path& path) {
  const Destination d = destination_of(path);
  if (d.direct) {
    if (::access(d.path.c_str(), W_OK) != 0) {
      throw InputError("cannot write '" + path.string() + "': " + std::strerror(errno));
    }
    return;
  }
  const fs::path dir = folder_of(d.path);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError("cannot write '" + path.string() + "': the folder '" + dir.string() + "' does not exist");
  }
  // The real name when it is new (the file system may refuse it: too long, invalid), else a temporary.
  const TrackedFile probe = new_tracked_file(fs::exists(d.path, ec) ? temporary_sibling(d.path) : d.path, path);
}

}  // namespace helicoseir
