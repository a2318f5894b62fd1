#include "common/TrackedFile.hpp"

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <pthread.h>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "common/Errors.hpp"

namespace helicoseir {
namespace fs = std::filesystem;

namespace {

constexpr std::array kSignals{SIGINT, SIGTERM, SIGHUP, SIGQUIT};

// The tracked paths, for the signal handler, which may neither allocate nor lock: fixed slots of pointers
// to strings allocated outside it. A run defers all its renames to the end, so every file of `reproduce`
// (about 80) is pending at once; 1024 leaves ample room.
constexpr std::size_t kSlots = 1024;
std::array<std::atomic<char*>, kSlots> g_paths{};
static_assert(std::atomic<char*>::is_always_lock_free, "the signal handler reads the slots");

extern "C" void remove_tracked_and_reraise(int signal) {
  for (auto& slot : g_paths) {
    if (const char* path = slot.load()) ::unlink(path);
  }
  for (auto& slot : g_paths) {  // then the folders, now empty
    if (const char* path = slot.load()) ::rmdir(path);
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);  // delivered when the handler returns: the process ends by this signal
}

// Installed where the disposition is the default; an ignored signal stays ignored (nohup, background jobs).
void install_handlers() {
  for (const int s : kSignals) {
    struct sigaction current {};
    if (::sigaction(s, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
    struct sigaction handler {};
    handler.sa_handler = remove_tracked_and_reraise;
    sigemptyset(&handler.sa_mask);
    ::sigaction(s, &handler, nullptr);
  }
}

int track(const fs::path& path) {
  install_handlers();
  char* copy = ::strdup(path.c_str());
  if (copy == nullptr) throw std::bad_alloc();
  for (std::size_t i = 0; i < kSlots; ++i) {
    char* expected = nullptr;
    if (g_paths[i].compare_exchange_strong(expected, copy)) return static_cast<int>(i);
  }
  std::free(copy);
  throw std::length_error("more than 1024 output files pending at once");
}

void release(int slot) {
  if (slot >= 0) std::free(g_paths[static_cast<std::size_t>(slot)].exchange(nullptr));
}

}  // namespace

TrackedFile::TrackedFile(fs::path path) : path_(std::move(path)), slot_(track(path_)) {}

TrackedFile::TrackedFile(TrackedFile&& other) noexcept : path_(std::move(other.path_)), slot_(other.slot_) {
  other.slot_ = -1;
}

TrackedFile::~TrackedFile() {
  if (slot_ < 0) return;
  std::remove(path_.c_str());  // a file, or an empty folder
  release(slot_);
}

void TrackedFile::rename_to(const fs::path& target) {
  if (::rename(path_.c_str(), target.c_str()) != 0) {
    throw InputError("cannot replace '" + target.string() + "': " + std::strerror(errno));
  }
  disown();
}

void TrackedFile::disown() {
  release(slot_);
  slot_ = -1;
}

SignalHold::SignalHold() {
  sigset_t held;
  sigemptyset(&held);
  for (const int s : kSignals) sigaddset(&held, s);
  ::pthread_sigmask(SIG_BLOCK, &held, &previous_);
}

SignalHold::~SignalHold() { ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

}  // namespace helicoseir
