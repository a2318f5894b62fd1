#include "common/AtomicFile.hpp"

#include <fstream>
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
}  // namespace

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& fill) {
  const fs::path tmp = temporary_sibling(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write '" + path.string() + "': the folder is not writable");
    fill(out);
    out.flush();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw InputError("writing '" + path.string() + "' failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError("cannot replace '" + path.string() + "': " + ec.message());
  }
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
  const fs::path probe = temporary_sibling(dir / "write-probe");
  std::ofstream out(probe);
  if (!out) throw InputError("--out '" + dir.string() + "' is not writable");
  out.close();
  fs::remove(probe, ec);
}

}  // namespace helicoseir
