#include "output/Figure.hpp"

#include <cstdlib>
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

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

// Renders the script into `target` through a temporary file, renamed only if gnuplot produced it.
bool render_one(const fs::path& dir, const Figure& f, const std::string& terminal, const std::string& ext) {
  TemporaryFile tmp(dir / (f.name + ext));
  {
    Gnuplot gp("gnuplot 1>&2");
    gp << "cd '" << dir.string() << "'\n"
       << "set terminal " << terminal << " size " << f.width << "," << f.height << "\n"
       << "set output '" << tmp.path().filename().string() << "'\n"
       << "load '" << f.name << ".gp'\n"
       << "set output\n";
  }
  std::error_code ec;
  if (!fs::exists(tmp.path()) || fs::file_size(tmp.path(), ec) == 0) return false;
  tmp.commit();
  return true;
}

}  // namespace

bool render(const fs::path& dir, const Figure& f) {
  for (const DataFile& d : f.data) write_file_atomically(dir / d.name, d.content);
  write_file_atomically(dir / (f.name + ".gp"),
                        "# " + f.name + ": choose a terminal and output, then `load '" + f.name + ".gp'`\n" +
                            figure_preamble() + f.script);
  if (!gnuplot_available()) return false;
  const bool png = render_one(dir, f, "pngcairo enhanced font 'Sans,12'", ".png");
  const bool svg = render_one(dir, f, "svg enhanced font 'Sans,12' background rgb 'white'", ".svg");
  return png && svg;
}

}  // namespace helicoseir::output
