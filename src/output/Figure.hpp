#pragma once
// A figure is its data plus a gnuplot script; both are written beside the rendered PNG, SVG and PDF so that
// users can restyle it (`gnuplot NAME.gp` after choosing a terminal). Rendering goes through
// gnuplot-iostream; every file is written atomically.
#include <filesystem>
#include <string>
#include <vector>

namespace helicoseir::output {

struct DataFile {
  std::string name;     // file name inside the output folder, e.g. "diagram_branches.csv"
  std::string content;  // CSV with a header line
};

struct Figure {
  std::string name;             // base name: NAME.gp, NAME.png, NAME.svg, NAME.pdf
  std::string script;           // gnuplot commands that plot, data files referenced by their names
  std::vector<DataFile> data;   // written before the script is run
  int width = 1000;             // nominal pixels: SVG points; the PNG has twice as many, the PDF 1/72 in each
  int height = 700;
};

// Common style: CSV input with a header line, sans font, grid.
std::string figure_preamble();

// With rendering off (`--no-figures`), render() writes only the data files and the scripts: batch runs
// and benchmarks skip gnuplot, and the figures can still be drawn later from what was written.
void set_rendering(bool enabled);

// Writes the data files and NAME.gp into `dir`, then NAME.png, NAME.svg and NAME.pdf when gnuplot is available.
// Returns false (and writes only data and script) when gnuplot is missing or fails.
bool render(const std::filesystem::path& dir, const Figure& figure);
// The same for several figures, all rendered concurrently; true when every one was drawn.
bool render(const std::filesystem::path& dir, const std::vector<Figure>& figures);
// The names of the files render() wrote for `figures`: every data file and script, and when `drawn` (its
// result) the PNG, SVG and PDF of each; so that a command's "wrote" line lists exactly what is there.
std::vector<std::string> written_files(const std::vector<Figure>& figures, bool drawn);
// A Markdown image of the rendered figure NAME.png, or when it was not drawn a link to its script NAME.gp:
// a report never links a file that is not there. `name` may start with a folder.
std::string markdown_figure(const std::string& caption, const std::string& name, bool drawn);
// Whether `written` (written_files) holds the rendered figure NAME.png.
bool was_drawn(const std::vector<std::string>& written, const std::string& name);
// "wrote DIR/{a,b,c}": the files a command wrote into `dir`, in the order given.
std::string wrote_line(const std::string& dir, const std::vector<std::string>& names);
// Writes the data files and NAME.gp, then NAME.gif: an animated GIF with one frame per plot command of the
// script, `delay` hundredths of a second apart. Returns false when it was not drawn.
bool render_animation(const std::filesystem::path& dir, const Figure& animation, int delay);

}  // namespace helicoseir::output
