#include "output/Figure.hpp"

#include <algorithm>
#include <cstdlib>
#include <fcntl.h>
#include <memory>
#include <sstream>
#include <unistd.h>
#include <gnuplot-iostream.h>

#include "common/AtomicFile.hpp"
#include "output/Quoting.hpp"

namespace helicoseir::output {
namespace fs = std::filesystem;

std::string figure_preamble() {
  return "set datafile separator ','\n"
         "set key autotitle columnhead\n"
         "set grid lc rgb '#dddddd'\n"
         "set border lw 1.2\n"
         // Okabe and Ito's palette: told apart by colour-blind readers and in print (the default's mode-5
         // yellow vanishes on white). Modes 1, 2, ... take these in order; black stays the vertical state's.
         "set linetype 1 lc rgb '#0072B2'\nset linetype 2 lc rgb '#D55E00'\nset linetype 3 lc rgb '#009E73'\n"
         "set linetype 4 lc rgb '#CC79A7'\nset linetype 5 lc rgb '#E69F00'\nset linetype 6 lc rgb '#56B4E9'\n"
         "set linetype 7 lc rgb '#7F7F7F'\nset linetype 8 lc rgb '#A6761D'\nset linetype cycle 8\n";
}

namespace {

bool g_rendering = true;

// Looked up in PATH by hand: std::system() would ignore SIGINT and SIGQUIT while its shell runs, so a Ctrl-C
// at that moment would kill only the shell, and the run would go on and commit its data without figures.
bool gnuplot_available() {
  static const bool available = [] {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');) {
      if (::access(((dir.empty() ? fs::path(".") : fs::path(dir)) / "gnuplot").c_str(), X_OK) == 0) return true;
    }
    return false;
  }();
  return available;
}

// gnuplot runs in a scratch folder (below), so that no user path enters a script; the folder reaches the
// shell as one quoted word (absolute: a relative one would be looked up in CDPATH). gnuplot's messages go to
// our stderr, except the gif terminal's frame count, which is chatter.
std::string gnuplot_command(const fs::path& folder) {
  return "cd " + shell_quoted(fs::absolute(folder).string()) +
         " && gnuplot 2>&1 >/dev/null | { grep -v ' frames in animation sequence$' >&2 || true; }";
}

// gnuplot's working folder for one render(): links named as the figures' data files and scripts to wherever
// their content is now (the temporaries of an OutputRun before its commit), removed once gnuplot is done.
class ScriptFolder {
 public:
  ScriptFolder(const fs::path& dir, const std::vector<Figure>& figures) : folder_(make_folder(dir)) {
    for (const Figure& f : figures) {
      for (const DataFile& d : f.data) link(dir / d.name);
      link(dir / (f.name + ".gp"));
    }
  }
  const fs::path& path() const { return folder_.path(); }

 private:
  // Each name is tracked before it is created: a signal in between must find it to remove it (an untracked
  // link would also keep the folder from being removed).
  static TrackedFile make_folder(const fs::path& dir) {
    TrackedFile folder(temporary_sibling(dir / "gnuplot"));
    std::error_code ec;
    fs::create_directory(folder.path(), ec);  // a failure shows as figures not drawn: nothing to load
    return folder;
  }
  void link(const fs::path& file) {
    const TrackedFile& name = links_.emplace_back(folder_.path() / file.filename());
    std::error_code ec;
    fs::create_symlink(fs::absolute(current_content(file)), name.path(), ec);
    if (!ec) return;
    links_.back().disown();  // not ours to remove: the name may be an earlier link to the same file
    links_.pop_back();
  }

  TrackedFile folder_;              // removed after the links in it
  std::vector<TrackedFile> links_;
};

// One terminal's rendering, running in its own gnuplot process into a temporary file that is committed with
// the data (at the end of an OutputRun). gnuplot writes through a descriptor it inherits (/dev/fd/N), never
// by name: after Ctrl-C removed the temporary, a gnuplot that is still starting up then cannot create it
// again and leave it behind.
class Rendering {
 public:
  Rendering(const fs::path& dir, const ScriptFolder& sources, const Figure& f, const std::string& terminal,
            const std::string& ext)
      : file_(dir / (f.name + ext)),
        fd_(::open(file_.path().c_str(), O_WRONLY | O_CREAT | (file_.direct() ? O_APPEND : O_TRUNC), 0644)) {
    if (fd_ < 0) return;  // nothing to render into: finish() reports it
    gnuplot_ = std::make_unique<Gnuplot>(gnuplot_command(sources.path()));
    *gnuplot_ << "set terminal " << terminal << "\n"
              << "set output '/dev/fd/" << fd_ << "'\n"
              << "load " << gnuplot_quoted(f.name + ".gp") << "\n"
              << "set output\n";
    gnuplot_->flush();
  }
  // Waits for gnuplot and renames the file over the target if it was produced.
  bool finish() {
    gnuplot_.reset();
    if (fd_ < 0) return false;
    std::error_code ec;
    if (!fs::exists(file_.path()) || fs::file_size(file_.path(), ec) == 0) return false;
    file_.commit();
    return true;
  }
  ~Rendering() {
    gnuplot_.reset();  // gnuplot may still be writing through fd_
    if (fd_ >= 0) ::close(fd_);
  }
  Rendering(const Rendering&) = delete;
  Rendering& operator=(const Rendering&) = delete;

 private:
  StagedFile file_;
  int fd_;
  std::unique_ptr<Gnuplot> gnuplot_;
};

// Every figure in three forms: PNG at twice its nominal size (print resolution: 2000 pixels across a page
// width is about 290 dpi), SVG and PDF (vector, for the paper), all with the same proportions, so that one
// script's layout holds in each.
struct Terminal {
  const char* setting;
  const char* extension;
  double units_per_pixel;  // the terminal's size unit per nominal pixel (PDF sizes are in inches)
  const char* unit;
};
constexpr Terminal kTerminals[] = {
    {"pngcairo enhanced font 'Sans,12' fontscale 2 linewidth 2 pointscale 2", ".png", 2.0, ""},
    {"svg enhanced font 'Sans,12' background rgb 'white'", ".svg", 1.0, ""},
    {"pdfcairo enhanced font 'Sans,12'", ".pdf", 1.0 / 72.0, "in"},
};

std::string terminal_setting(const Terminal& t, const Figure& f) {
  std::ostringstream s;
  s << t.setting << " size " << f.width * t.units_per_pixel << t.unit << ',' << f.height * t.units_per_pixel << t.unit;
  return s.str();
}

}  // namespace

void set_rendering(bool enabled) { g_rendering = enabled; }

bool render(const fs::path& dir, const Figure& figure) { return render(dir, std::vector<Figure>{figure}); }

namespace {

void write_sources(const fs::path& dir, const Figure& f) {
  // Quoted first: a name that gnuplot cannot read is refused before anything is written or run.
  const std::string load = "load " + gnuplot_quoted(f.name + ".gp");
  for (const DataFile& d : f.data) write_file_atomically(dir / d.name, d.content);
  write_file_atomically(dir / (f.name + ".gp"),
                        "# " + f.name + ": choose a terminal and output, then `" + load + "`\n" + figure_preamble() +
                            f.script);
}

}  // namespace

bool render(const fs::path& dir, const std::vector<Figure>& figures) {
  for (const Figure& f : figures) write_sources(dir, f);
  if (!g_rendering || !gnuplot_available()) return false;
  // Every figure's PNG, SVG and PDF render concurrently, one gnuplot each.
  const ScriptFolder sources(dir, figures);
  std::vector<std::unique_ptr<Rendering>> renderings;
  for (const Figure& f : figures) {
    for (const Terminal& t : kTerminals) {
      renderings.push_back(std::make_unique<Rendering>(dir, sources, f, terminal_setting(t, f), t.extension));
    }
  }
  bool all_done = true;
  for (const auto& r : renderings) all_done = r->finish() && all_done;
  return all_done;
}

std::vector<std::string> written_files(const std::vector<Figure>& figures, bool drawn) {
  std::vector<std::string> names;
  for (const Figure& f : figures) {
    for (const DataFile& d : f.data) {  // figures may share a data file: it is one file
      if (std::find(names.begin(), names.end(), d.name) == names.end()) names.push_back(d.name);
    }
    names.push_back(f.name + ".gp");
    if (!drawn) continue;
    for (const Terminal& t : kTerminals) names.push_back(f.name + t.extension);
  }
  return names;
}

std::string markdown_figure(const std::string& caption, const std::string& name, bool drawn) {
  return drawn ? "![" + caption + "](" + name + ".png)" : "[" + caption + " (gnuplot script)](" + name + ".gp)";
}

bool was_drawn(const std::vector<std::string>& written, const std::string& name) {
  return std::find(written.begin(), written.end(), name + ".png") != written.end();
}

std::string wrote_line(const std::string& dir, const std::vector<std::string>& names) {
  std::string line = "wrote " + dir + "/{";
  for (std::size_t k = 0; k < names.size(); ++k) line += (k ? "," : "") + names[k];
  return line + "}";
}

bool render_animation(const fs::path& dir, const Figure& animation, int delay) {
  write_sources(dir, animation);
  if (!g_rendering || !gnuplot_available()) return false;
  const ScriptFolder sources(dir, {animation});
  const std::string terminal = "gif animate delay " + std::to_string(delay) + " font 'Sans,11' size " +
                               std::to_string(animation.width) + "," + std::to_string(animation.height);
  Rendering gif(dir, sources, animation, terminal, ".gif");
  return gif.finish();
}

}  // namespace helicoseir::output
