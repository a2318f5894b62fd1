#pragma once
// The reports of the sweep in space (`stability --3d --modes N-M`, and reproduce's window map): the table of
// every sampled state (stability3d.csv), the flutter windows (flutter_windows.csv), the bifurcation diagram
// with the verdict in space, the Krein diagram, the growth rate against alpha, and report.md linking them.
#include <filesystem>
#include <string>
#include <vector>

#include "gyroscopic/GyroscopicSweep.hpp"
#include "output/Figure.hpp"

namespace helicoseir::report {

// Lowest eigenvalues per row of stability3d.csv (a fixed column count).
inline constexpr int kSweepFrequencies = 8;

// mode,alpha,y_free,verdict,max_real_part,flutter_frequency,negative_in_plane,negative_out_of_plane,
// unstable_count,im_1,krein_1,...,im_8,krein_8,flags: the imaginary parts of the 8 listed eigenvalues of smallest
// modulus (sqrt(g/l)) with their Krein signs (0 off the axis); empty fields where fewer are listed, and an
// empty flutter_frequency unless the verdict is flutter; flags: out_of_plane_count, in_plane_count (a negative
// count other than the continuum's: a coarse mesh), frequency_pair_order (StateWarning::FrequencyPairReversed)
// or locking, ';'-separated.
std::string stability3d_csv(const gyroscopic::GyroscopicSweep& sweep);
// mode,alpha_start,alpha_end,max_growth,alpha_at_max,frequency
std::string flutter_windows_csv(const gyroscopic::GyroscopicSweep& sweep);

// y_free against alpha per mode, stable solid, flutter dashed, divergence dotted, window edges marked.
output::Figure spatial_diagram_figure(const gyroscopic::GyroscopicSweep& sweep, const gyroscopic::GyroscopicSweepOptions& options);
// Im(lambda) against alpha per branch, coloured by Krein signature, off-axis eigenvalues marked, windows shaded.
output::Figure krein_figure(const gyroscopic::GyroscopicSweep& sweep);
// The largest real part against alpha per mode (drawn from stability3d.csv, krein_figure's data).
output::Figure growth_figure(const gyroscopic::GyroscopicSweep& sweep, const gyroscopic::GyroscopicSweepOptions& options);

// The windows as a Markdown table (or a sentence saying there is none).
std::string flutter_windows_markdown(const gyroscopic::GyroscopicSweep& sweep);
// The markdown of report.md: the windows and the branches as tables (failed states listed), the figures
// linked when `figures_drawn`.
std::string spatial_report(const gyroscopic::GyroscopicSweep& sweep, const gyroscopic::GyroscopicSweepOptions& options, bool figures_drawn);

// Writes stability3d.csv, flutter_windows.csv, the three figures (data, scripts and, when rendering is on,
// PNG and SVG) and report.md into `dir`; returns the names of every file written, in order.
std::vector<std::string> write_spatial_outputs(const std::filesystem::path& dir, const gyroscopic::GyroscopicSweep& sweep, const gyroscopic::GyroscopicSweepOptions& options);

// "stability --3d: B branches, S states, W flutter windows (mode m [a, b], ...); wrote OUT/{...}" and a newline.
std::string spatial_summary(const gyroscopic::GyroscopicSweep& sweep, const std::string& out,
                            const std::vector<std::string>& written);
// Empty when every state converged; else which did not, for the error that ends the command (exit 3).
std::string spatial_failure_summary(const gyroscopic::GyroscopicSweep& sweep, const std::string& out);

}  // namespace helicoseir::report
