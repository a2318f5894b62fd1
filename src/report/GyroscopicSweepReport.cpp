#include "report/GyroscopicSweepReport.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "common/AtomicFile.hpp"
#include "common/Format.hpp"
#include "report/GyroscopicReport.hpp"

namespace helicoseir::report {

namespace {

using gyroscopic::Verdict;

// Okabe-Ito: told apart by colour-blind readers and in print; the vertical state black, yellow left out
// (invisible on white).
std::string mode_colour(int mode) {
  static const char* const palette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9"};
  return mode == 0 ? "#000000" : palette[(mode - 1) % 6];
}
constexpr const char* kKreinPlus = "#0072B2";
constexpr const char* kKreinMinus = "#D55E00";

std::string branch_name(int mode) { return mode == 0 ? "vertical state" : "mode " + std::to_string(mode); }

// The branches that have samples (a mode born beyond alpha_max has none).
std::vector<const gyroscopic::GyroscopicBranch*> drawn_branches(const gyroscopic::GyroscopicSweep& sweep) {
  std::vector<const gyroscopic::GyroscopicBranch*> drawn;
  for (const auto& b : sweep.branches) {
    if (!b.samples.empty()) drawn.push_back(&b);
  }
  return drawn;
}

// The styles a branch is drawn in, from the verdict: solid, dashed, dotted.
int style_of(Verdict v) { return v == Verdict::Stable ? 0 : v == Verdict::Flutter ? 1 : 2; }

// A point of a branch's curve: a sample, or a window edge between two samples (y interpolated).
struct CurvePoint {
  double alpha, y;
  int style;
  bool edge;
};

std::vector<CurvePoint> curve_of(const gyroscopic::GyroscopicBranch& b) {
  std::vector<CurvePoint> points;
  for (const auto& s : b.samples) points.push_back({s.alpha, s.y_free, style_of(s.spectrum.verdict), false});
  for (const gyroscopic::FlutterWindow& w : b.windows) {
    for (const double edge : {w.alpha_start, w.alpha_end}) {
      const auto after = std::lower_bound(points.begin(), points.end(), edge,
                                          [](const CurvePoint& p, double a) { return p.alpha < a; });
      if (after == points.begin() || after == points.end()) continue;  // at the sweep's ends: nothing to split
      const CurvePoint& before = *(after - 1);
      const double t = (edge - before.alpha) / (after->alpha - before.alpha);
      points.insert(after, {edge, before.y + t * (after->y - before.y), 0, true});
    }
  }
  return points;
}

// The style of the segment between two neighbouring curve points: an edge takes its neighbour's, so that the
// style changes exactly at the edge; two samples of different verdicts (a change the sweep did not locate)
// are drawn in the less stable style.
int segment_style(const CurvePoint& a, const CurvePoint& b) {
  if (a.edge) return b.style;
  if (b.edge) return a.style;
  return std::max(a.style, b.style);
}

// mode,alpha,y_free,style: each run of one style a block, blank lines between (gnuplot draws a block as one
// line); neighbouring runs share their end point.
std::string runs_csv(const gyroscopic::GyroscopicSweep& sweep) {
  std::ostringstream out;
  out << "mode,alpha,y_free,style\n";
  for (const auto* b : drawn_branches(sweep)) {
    const std::vector<CurvePoint> c = curve_of(*b);
    const auto row = [&](const CurvePoint& p, int style) {
      out << b->mode << ',' << format_number(p.alpha) << ',' << format_number(p.y) << ',' << style << '\n';
    };
    if (c.size() == 1) row(c[0], c[0].style);
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
      const int style = segment_style(c[i], c[i + 1]);
      if (i == 0 || style != segment_style(c[i - 1], c[i])) {
        if (i > 0) out << '\n';
        row(c[i], style);
      }
      row(c[i + 1], style);
    }
    out << "\n\n";
  }
  return out.str();
}

std::string edges_csv(const gyroscopic::GyroscopicSweep& sweep) {
  std::ostringstream out;
  out << "mode,alpha,y_free\n";
  for (const auto* b : drawn_branches(sweep)) {
    for (const CurvePoint& p : curve_of(*b)) {
      if (p.edge) out << b->mode << ',' << format_number(p.alpha) << ',' << format_number(p.y) << '\n';
    }
  }
  return out.str();
}

std::string panel_layout(std::size_t panels, output::Figure& f) {
  const int n = static_cast<int>(std::max<std::size_t>(panels, 1));
  const int columns = std::min(n, 3);
  const int rows = (n + columns - 1) / columns;
  f.width = 440 * columns;
  f.height = 340 * rows + 60;
  return std::to_string(rows) + "," + std::to_string(columns);
}

std::string window_shading(const gyroscopic::GyroscopicBranch& b) {
  std::ostringstream s;
  for (const gyroscopic::FlutterWindow& w : b.windows) {
    s << "set object rect from " << format_number(w.alpha_start) << ", graph 0 to " << format_number(w.alpha_end)
      << ", graph 1 fc rgb '#e4e4e4' fs solid noborder behind\n";
  }
  return s.str();
}

}  // namespace

std::string flutter_windows_markdown(const gyroscopic::GyroscopicSweep& sweep) {
  std::ostringstream s;
  for (const auto& b : sweep.branches) {
    for (const gyroscopic::FlutterWindow& w : b.windows) {
      s << "| " << w.mode << " | " << format_number(w.alpha_start, 6) << (w.open_start ? " (first sample)" : "")
        << " | " << format_number(w.alpha_end, 6) << (w.open_end ? " (alpha_max)" : "") << " | "
        << format_number(w.alpha_end - w.alpha_start, 4) << " | " << format_number(w.max_growth, 4) << " | "
        << format_number(w.alpha_at_max, 6) << " | " << format_number(w.frequency, 4) << " |\n";
    }
  }
  if (s.str().empty()) return "No flutter window was found in the sweep.\n";
  return "| mode | alpha_start | alpha_end | width | max growth (sqrt(g/l)) | alpha at max | frequency (sqrt(g/l)) |\n"
         "|---|---|---|---|---|---|---|\n" + s.str();
}

namespace {

// The states that failed, with the reason the library gave.
std::string failures_table(const gyroscopic::GyroscopicSweep& sweep) {
  std::ostringstream s;
  for (const auto& b : sweep.branches) {
    for (const auto& f : b.failures) s << "| " << b.mode << " | " << format_number(f.alpha, 6) << " | " << f.detail << " |\n";
  }
  if (s.str().empty()) return "";
  return "\nThese states did not converge and are not in stability3d.csv:\n\n| mode | alpha | reason |\n|---|---|---|\n" +
         s.str();
}

// Per branch: the sampled alpha range and how many samples had each verdict.
std::string branch_table(const gyroscopic::GyroscopicSweep& sweep) {
  std::ostringstream s;
  s << "| branch | sampled alpha | samples | stable | flutter | divergence | negative stiffness (in, out of plane) |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const auto* b : drawn_branches(sweep)) {
    std::map<Verdict, int> count;
    std::set<std::pair<int, int>> negative;
    for (const auto& p : b->samples) {
      ++count[p.spectrum.verdict];
      negative.insert({p.spectrum.negative_in_plane, p.spectrum.negative_out_of_plane});
    }
    std::string counts;
    for (const auto& [in, out] : negative) counts += (counts.empty() ? "" : "; ") + std::to_string(in) + ", " + std::to_string(out);
    s << "| " << branch_name(b->mode) << " | " << format_number(b->samples.front().alpha, 6) << " to "
      << format_number(b->samples.back().alpha, 6) << " | " << b->samples.size() << " | " << count[Verdict::Stable] << " | " << count[Verdict::Flutter] << " | "
      << count[Verdict::Divergence] << " | " << counts << " |\n";
  }
  for (const auto& b : sweep.branches) {  // the modes born above alpha-max, skipped
    if (b.samples.empty() && b.failures.empty()) {
      s << "\n" << branch_name(b.mode) << " exists only above alpha_" << b.mode << " = "
        << format_number(b.alpha_start, 6) << ", beyond the sweep.\n";
    }
  }
  return s.str();
}

// A sample's flag in stability3d.csv, and what it means for report.md.
const char* flag_name(gyroscopic::StateWarning w) {
  switch (w) {
    case gyroscopic::StateWarning::OutOfPlaneCountMismatch: return "out_of_plane_count";
    case gyroscopic::StateWarning::InPlaneCountMismatch: return "in_plane_count";
    case gyroscopic::StateWarning::FrequencyPairReversed: return "frequency_pair_order";
    case gyroscopic::StateWarning::PlanarLocking: return "locking";
  }
  return "locking";  // unreachable: every enumerator is handled above
}

const char* flag_meaning(gyroscopic::StateWarning w) {
  switch (w) {
    case gyroscopic::StateWarning::OutOfPlaneCountMismatch:
      return "the out-of-plane negative stiffness count differs from the continuum's (a coarse mesh's false divergence)";
    case gyroscopic::StateWarning::InPlaneCountMismatch: return "the in-plane negative stiffness count differs from the continuum's";
    case gyroscopic::StateWarning::FrequencyPairReversed:
      return "the discretization reverses a pair of the mode's rotating-frame frequencies at its branch point: a "
             "flutter window next to the branch point may be false";
    case gyroscopic::StateWarning::PlanarLocking: return "the planar statics suspect locking";
  }
  return "";  // unreachable: every enumerator is handled above
}

// The mesh flags of a sample, ';'-separated (empty when none).
std::string flags(const std::vector<gyroscopic::StateWarning>& warnings) {
  std::string f;
  for (const gyroscopic::StateWarning w : warnings) {
    if (!f.empty()) f += ';';
    f += flag_name(w);
  }
  return f;
}

// Per branch and flag, how many samples carry it (empty when none does).
std::string flags_table(const gyroscopic::GyroscopicSweep& sweep) {
  std::ostringstream s;
  for (const auto& b : sweep.branches) {
    std::map<gyroscopic::StateWarning, int> count;
    for (const auto& p : b.samples) {
      for (const gyroscopic::StateWarning w : p.warnings) ++count[w];
    }
    for (const auto& [w, n] : count) {
      s << "| " << branch_name(b.mode) << " | `" << flag_name(w) << "` | " << n << " of " << b.samples.size() << " | "
        << flag_meaning(w) << " |\n";
    }
  }
  if (s.str().empty()) return "";
  return "\nFlagged states (the `flags` column of stability3d.csv; more --elements remove them):\n\n"
         "| branch | flag | samples | meaning |\n|---|---|---|---|\n" + s.str();
}

// One row of stability3d.csv.
void sample_row(std::ostream& out, int mode, const gyroscopic::GyroscopicSample& p) {
  const gyroscopic::GyroscopicSpectrum& s = p.spectrum;
  out << mode << ',' << format_number(p.alpha) << ',' << format_number(p.y_free) << ',' << verdict_name(s.verdict)
      << ',' << format_number(s.growth_rate) << ',' << (s.verdict == Verdict::Flutter ? format_number(s.frequency) : "")
      << ',' << s.negative_in_plane << ',' << s.negative_out_of_plane << ',' << s.unstable_count;
  for (std::size_t k = 0; k < static_cast<std::size_t>(kSweepFrequencies); ++k) {
    if (k < s.eigenvalues.size()) {
      out << ',' << format_number(s.eigenvalues[k].imag()) << ',' << s.krein[k];
    } else {
      out << ",,";
    }
  }
  out << ',' << flags(p.warnings) << '\n';
}

}  // namespace

std::string stability3d_csv(const gyroscopic::GyroscopicSweep& sweep) {
  std::ostringstream out;
  out << "mode,alpha,y_free,verdict,max_real_part,flutter_frequency,negative_in_plane,negative_out_of_plane,"
         "unstable_count";
  for (int k = 1; k <= kSweepFrequencies; ++k) out << ",im_" << k << ",krein_" << k;
  out << ",flags\n";
  for (const auto& b : sweep.branches) {
    for (const auto& p : b.samples) sample_row(out, b.mode, p);
  }
  return out.str();
}

std::string flutter_windows_csv(const gyroscopic::GyroscopicSweep& sweep) {
  std::ostringstream out;
  out << "mode,alpha_start,alpha_end,max_growth,alpha_at_max,frequency\n";
  for (const auto& b : sweep.branches) {
    for (const gyroscopic::FlutterWindow& w : b.windows) {
      out << w.mode << ',' << format_number(w.alpha_start) << ',' << format_number(w.alpha_end) << ','
          << format_number(w.max_growth) << ',' << format_number(w.alpha_at_max) << ',' << format_number(w.frequency)
          << '\n';
    }
  }
  return out.str();
}

output::Figure spatial_diagram_figure(const gyroscopic::GyroscopicSweep& sweep,
                                      const gyroscopic::GyroscopicSweepOptions& options) {
  output::Figure f{"diagram_3d", "", {{"diagram_3d_runs.csv", runs_csv(sweep)}, {"diagram_3d_edges.csv", edges_csv(sweep)}},
                   1200, 700};
  std::ostringstream s;
  s << "set title 'Relative equilibria and their stability in space (" << mesh_text(options.model, options.analysis.elements)
    << ", damping " << format_number(options.spectrum.damping, 4) << " sqrt(g/l); mirror branches -y alike)'\n"
       "set xlabel 'alpha = omega^2 l / g'\nset ylabel 'free-end radius y_{free} / l'\n"
       "set offsets 0, 0, graph 0.06, graph 0.03\nset key outside right top vertical Left reverse spacing 1.2\n"
       "plot ";
  const char* const styles[] = {"lw 2.5", "lw 3.5 dt (6,4)", "lw 2 dt (2,3)"};
  for (const auto* b : drawn_branches(sweep)) {
    const int mode = b->mode;
    const std::string pick = "(($1==" + std::to_string(mode) + " && $4==";
    for (int style = 0; style < 3; ++style) {
      s << "'diagram_3d_runs.csv' using 2:" << pick << style << ") ? $3 : NaN) with lines " << styles[style]
        << " lc rgb '" << mode_colour(mode) << "' " << (style == 0 ? "title '" + branch_name(mode) + "'" : "notitle")
        << ", \\\n  ";
    }
  }
  s << "'diagram_3d_edges.csv' using 2:3 with points pt 9 ps 1.6 lc rgb '#000000' title 'flutter window edge', \\\n"
       "  keyentry with lines lw 2.5 lc rgb '#555555' title 'stable', \\\n"
       "  keyentry with lines lw 3.5 dt (6,4) lc rgb '#555555' title 'flutter', \\\n"
       "  keyentry with lines lw 2 dt (2,3) lc rgb '#555555' title 'divergence'\n";
  f.script = s.str();
  return f;
}

output::Figure krein_figure(const gyroscopic::GyroscopicSweep& sweep) {
  output::Figure f;
  f.name = "krein";
  f.data = {{"stability3d.csv", stability3d_csv(sweep)}};
  const auto branches = drawn_branches(sweep);
  std::ostringstream s;
  s << "set multiplot layout " << panel_layout(branches.size(), f)
    << " title 'Im(lambda) of the " << kSweepFrequencies
    << " eigenvalues of smallest modulus: Krein +1 blue, -1 vermillion, off the axis black "
       "(flutter windows shaded)'\n"
       "set xlabel 'alpha'\nset ylabel 'Im(lambda) / sqrt(g/l)'\nunset key\nset offsets 0, 0, graph 0.04, 0\n";
  for (const auto* b : branches) {
    const std::string m = std::to_string(b->mode);
    s << "set title '" << branch_name(b->mode) << "'\n" << window_shading(*b) << "plot for [k=1:"
      << kSweepFrequencies << "] 'stability3d.csv' using 2:(($1==" << m
      << " && column(9+2*k)==1) ? column(8+2*k) : NaN) with points pt 7 ps 0.45 lc rgb '" << kKreinPlus << "', \\\n"
      << "  for [k=1:" << kSweepFrequencies << "] '' using 2:(($1==" << m
      << " && column(9+2*k)==-1) ? column(8+2*k) : NaN) with points pt 7 ps 0.45 lc rgb '" << kKreinMinus << "', \\\n"
      << "  for [k=1:" << kSweepFrequencies << "] '' using 2:(($1==" << m
      << " && column(9+2*k)==0) ? column(8+2*k) : NaN) with points pt 6 ps 0.7 lc rgb '#000000'\n"
      << "unset object\n";
  }
  s << "unset multiplot\n";
  f.script = s.str();
  return f;
}

output::Figure growth_figure(const gyroscopic::GyroscopicSweep& sweep,
                             const gyroscopic::GyroscopicSweepOptions& options) {
  output::Figure f{"growth_rate", "", {}, 1100, 600};
  // Drawn from krein's stability3d.csv: the two render together (write_spatial_outputs).
  std::ostringstream s;
  s << "set title 'Largest real part of the spectrum in space (0: stable; damping " << format_number(options.spectrum.damping, 4)
    << " sqrt(g/l))'\nset xlabel 'alpha = omega^2 l / g'\nset ylabel 'max Re(lambda) / sqrt(g/l)'\n"
       "set offsets 0, 0, graph 0.05, graph 0.02\nset key outside right top vertical Left reverse\nplot ";
  bool first = true;
  for (const auto* b : drawn_branches(sweep)) {
    s << (first ? "" : ", \\\n  ") << "'stability3d.csv' using 2:($1==" << b->mode
      << " ? $5 : NaN) with linespoints lw 2 pt 7 ps 0.4 lc rgb '" << mode_colour(b->mode) << "' title '"
      << branch_name(b->mode) << "'";
    first = false;
  }
  s << "\n";
  f.script = s.str();
  return f;
}

std::string spatial_report(const gyroscopic::GyroscopicSweep& sweep, const gyroscopic::GyroscopicSweepOptions& options,
                           bool figures_drawn) {
  std::ostringstream s;
  s << "# Stability in space (the Coriolis force)\n\n"
    << mesh_text(options.model, options.analysis.elements) << ", damping gamma = " << format_number(options.spectrum.damping, 6)
    << " sqrt(g/l) relative to the rotating frame. Each sampled planar relative equilibrium is linearized in "
       "space, (lambda^2 M + lambda (G + gamma M) + K) x = 0, with the rotation symmetry removed; verdict "
       "`stable` (no eigenvalue with positive real part), `flutter` (the most unstable one complex) or "
       "`divergence` (real). Data: [stability3d.csv](stability3d.csv), "
       "[flutter_windows.csv](flutter_windows.csv).\n\n";
  if (figures_drawn) {
    s << "![diagram in space](diagram_3d.png)\n\n![Krein diagram](krein.png)\n\n![growth rate](growth_rate.png)\n\n";
  }
  s << "## Flutter windows\n\nEdges located to " << format_number(options.edge_tolerance, 3)
    << " in alpha; every window at least " << format_number(options.narrowest_window, 3) << " wide is found.\n\n"
    << flutter_windows_markdown(sweep) << "\n## Branches\n\n" << branch_table(sweep) << flags_table(sweep) << failures_table(sweep);
  return s.str();
}

std::vector<std::string> write_spatial_outputs(const std::filesystem::path& dir, const gyroscopic::GyroscopicSweep& sweep,
                                               const gyroscopic::GyroscopicSweepOptions& options) {
  write_file_atomically(dir / "flutter_windows.csv", flutter_windows_csv(sweep));
  // stability3d.csv is the Krein figure's data.
  const std::vector<output::Figure> figures = {krein_figure(sweep), growth_figure(sweep, options),
                                               spatial_diagram_figure(sweep, options)};
  const bool drawn = output::render(dir, figures);
  std::vector<std::string> written = {"flutter_windows.csv"};
  for (const std::string& name : output::written_files(figures, drawn)) written.push_back(name);
  write_file_atomically(dir / "report.md", spatial_report(sweep, options, drawn));
  written.push_back("report.md");
  return written;
}

std::string spatial_summary(const gyroscopic::GyroscopicSweep& sweep, const std::string& out,
                            const std::vector<std::string>& written) {
  std::size_t states = 0;
  std::ostringstream windows;
  for (const auto& b : sweep.branches) {
    states += b.samples.size();
    for (const gyroscopic::FlutterWindow& w : b.windows) {
      windows << (windows.str().empty() ? "" : ", ") << "mode " << w.mode << " [" << format_number(w.alpha_start, 6)
              << ", " << format_number(w.alpha_end, 6) << "]";
    }
  }
  std::ostringstream s;
  s << "stability --3d: " << sweep.branches.size() << " branches, " << states << " states, "
    << (windows.str().empty() ? "no flutter window" : "flutter windows " + windows.str()) << "; "
    << output::wrote_line(out, written) << '\n';
  return s.str();
}

std::string spatial_failure_summary(const gyroscopic::GyroscopicSweep& sweep, const std::string& out) {
  std::ostringstream where;
  std::size_t failed = 0;
  for (const auto& b : sweep.branches) {
    if (b.status == gyroscopic::BranchStatus::Converged) continue;
    where << (where.str().empty() ? "" : "; ") << "mode " << b.mode << " at alpha";
    for (const auto& f : b.failures) where << ' ' << format_number(f.alpha, 6);
    failed += b.failures.size();
  }
  if (where.str().empty()) return "";
  return "stability --3d: " + std::to_string(failed) + " states did not converge (" + where.str() +
         "); the others are in " + out + "/stability3d.csv, the reasons in " + out +
         "/report.md; more --elements may help";
}

}  // namespace helicoseir::report
