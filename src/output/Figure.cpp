#include "output/Figure.hpp"

#include <cstdlib>
#include <fcntl.h>
#include <memory>
#include <unistd.h>
#include <gnuplot-iostream.h>

#include "common/AtomicFile.hpp"

namespace helicoseir::output {
namespace fs = std::filesystem;

std::string figure_preamble() {
  return "set datafile separator ','\n"
         "set key autotitle columnhead\n"
         "set grid lc rgb '#dddddd'\n"
         "set border lw 1.2\n";
}

namespace {

bool g_rendering = true;

bool gnuplot_available() {
  static const bool available = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  return available;
}

// gnuplot's messages go to our stderr, except the gif terminal's frame count, which is chatter.
const char* const kGnuplot =
    "gnuplot 2>&1 >/dev/null | { grep -v ' frames in animation sequence$' >&2 || true; }";

// One terminal's rendering, running in its own gnuplot process into a temporary file. gnuplot writes
// through a descriptor it inherits (/dev/fd/N), never by name: after Ctrl-C removed the temporary, a
// gnuplot that is still starting up then cannot create it again and leave it behind.
class Rendering {
 public:
  Rendering(const fs::path& dir, const Figure& f, const std::string& terminal, const std::string& ext)
      : tmp_(dir / (f.name + ext)),
        fd_(::open(tmp_.path().c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644)) {
    if (fd_ < 0) return;  // nothing to render into: finish() reports it
    gnuplot_ = std::make_unique<Gnuplot>(kGnuplot);
    *gnuplot_ << "cd '" << dir.string() << "'\n"
              << "set terminal " << terminal << " size " << f.width << "," << f.height << "\n"
              << "set output '/dev/fd/" << fd_ << "'\n"
              << "load '" << f.name << ".gp'\n"
              << "set output\n";
    gnuplot_->flush();
  }
  // Waits for gnuplot and renames the file over the target if it was produced.
  bool finish() {
    gnuplot_.reset();
    if (fd_ < 0) return false;
    std::error_code ec;
    if (!fs::exists(tmp_.path()) || fs::file_size(tmp_.path(), ec) == 0) return false;
    tmp_.commit();
    return true;
  }
  ~Rendering() {
    gnuplot_.reset();  // gnuplot may still be writing through fd_
    if (fd_ >= 0) ::close(fd_);
  }
  Rendering(const Rendering&) = delete;
  Rendering& operator=(const Rendering&) = delete;

 private:
  TemporaryFile tmp_;
  int fd_;
  std::unique_ptr<Gnuplot> gnuplot_;
};

}  // namespace

void set_rendering(bool enabled) { g_rendering = enabled; }

bool render(const fs::path& dir, const Figure& figure) { return render(dir, std::vector<Figure>{figure}); }

namespace {

void write_sources(const fs::path& dir, const Figure& f) {
  for (const DataFile& d : f.data) write_file_atomically(dir / d.name, d.content);
  write_file_atomically(dir / (f.name + ".gp"),
                        "# " + f.name + ": choose a terminal and output, then `load '" + f.name + ".gp'`\n" +
                            figure_preamble() + f.script);
}

}  // namespace

bool render(const fs::path& dir, const std::vector<Figure>& figures) {
  for (const Figure& f : figures) write_sources(dir, f);
  if (!g_rendering || !gnuplot_available()) return false;
  // Every figure's PNG and SVG render concurrently, one gnuplot each.
  std::vector<std::unique_ptr<Rendering>> renderings;
  for (const Figure& f : figures) {
    renderings.push_back(std::make_unique<Rendering>(dir, f, "pngcairo enhanced font 'Sans,12'", ".png"));
    renderings.push_back(
        std::make_unique<Rendering>(dir, f, "svg enhanced font 'Sans,12' background rgb 'white'", ".svg"));
  }
  bool all_done = true;
  for (const auto& r : renderings) all_done = r->finish() && all_done;
  return all_done;
}

bool render_animation(const fs::path& dir, const Figure& animation, int delay) {
  write_sources(dir, animation);
  if (!g_rendering || !gnuplot_available()) return false;
  Rendering gif(dir, animation, "gif animate delay " + std::to_string(delay) + " font 'Sans,11'", ".gif");
  return gif.finish();
}

}  // namespace helicoseir::output
