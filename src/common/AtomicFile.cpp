#include "common/AtomicFile.hpp"

#include <csignal>
#include <cstring>
#include <fstream>
#include <mutex>
#include <system_error>
#include <unistd.h>

#include "common/Errors.hpp"

namespace helicoseir {
namespace fs = std::filesystem;

namespace {

fs::path temporary_sibling(const fs::path& path) {
  std::string name = ".";
  name += path.filename().string();
  name += ".tmp.";
  name += std::to_string(::getpid());
  return path.parent_path() / name;
}

// The temporaries being written, for the signal handler: Ctrl-C removes them and leaves the previous
// versions of the targets untouched. Fixed slots, because a signal handler may not allocate.
constexpr int kSlots = 8;
char g_in_flight[kSlots][4096];
volatile std::sig_atomic_t g_slot_used[kSlots] = {};

extern "C" void remove_in_flight_and_reraise(int signal) {
  for (int i = 0; i < kSlots; ++i) {
    if (g_slot_used[i]) ::unlink(g_in_flight[i]);
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void install_interrupt_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    std::signal(SIGINT, remove_in_flight_and_reraise);
    std::signal(SIGTERM, remove_in_flight_and_reraise);
  });
}

}  // namespace

TemporaryFile::TemporaryFile(const fs::path& target) : target_(target), path_(temporary_sibling(target)) {
  install_interrupt_handlers();
  const std::string text = path_.string();
  for (int i = 0; i < kSlots && text.size() < sizeof g_in_flight[i]; ++i) {
    if (g_slot_used[i]) continue;
    std::memcpy(g_in_flight[i], text.c_str(), text.size() + 1);
    g_slot_used[i] = 1;
    slot_ = i;
    break;
  }
}

TemporaryFile::~TemporaryFile() {
  if (slot_ >= 0) g_slot_used[slot_] = 0;
  if (!committed_) {
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
}

void TemporaryFile::commit() {
  std::error_code ec;
  fs::rename(path_, target_, ec);
  if (ec) throw InputError("cannot replace '" + target_.string() + "': " + ec.message());
  committed_ = true;
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& fill) {
  TemporaryFile tmp(path);
  {
    std::ofstream out(tmp.path(), std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write '" + path.string() + "': the folder is not writable");
    fill(out);
    out.flush();
    if (!out) throw InputError("writing '" + path.string() + "' failed (disk full?)");
  }
  tmp.commit();
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  write_file_atomically(path, [&](std::ostream& out) { out << content; });
}

namespace {

// Creates and removes a file in `dir`: permission bits do not tell (root, read-only mounts, /proc).
bool can_create_files_in(const fs::path& dir) {
  const fs::path probe = temporary_sibling(dir / "write-probe");
  std::ofstream out(probe);
  if (!out) return false;
  out.close();
  std::error_code ignored;
  fs::remove(probe, ignored);
  return true;
}

}  // namespace

void ensure_writable_directory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError("--out '" + dir.string() + "' is not a folder that can be created: " + ec.message());
  }
  if (!can_create_files_in(dir)) throw InputError("--out '" + dir.string() + "' is not writable");
}

void ensure_writable_file(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError("cannot write '" + path.string() + "': it is a folder");
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  if (!fs::is_directory(dir, ec)) {
    throw InputError("cannot write '" + path.string() + "': the folder '" + dir.string() + "' does not exist");
  }
  if (!can_create_files_in(dir)) {
    throw InputError("cannot write '" + path.string() + "': the folder '" + dir.string() + "' is not writable");
  }
}

}  // namespace helicoseir
