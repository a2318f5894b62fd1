#pragma once
// The bifurcation diagram as files: its tables (branches.csv, special_points.csv, shapes.csv), the figure
// of y_free against alpha, the chain shapes at the labelled points, and the one-line summary. `diagram`,
// `compare` and `reproduce` write them from one continuation::BifurcationDiagram.
#include <filesystem>
#include <string>
#include <vector>

#include "continuation/BifurcationDiagram.hpp"
#include "output/Figure.hpp"

namespace helicoseir::report {

// branches.csv: mode,alpha,tau_free,y_free,x_free,t_top,phi_top_deg,top_tension,step,newton_iterations
std::string branches_csv(const continuation::BifurcationDiagram& d);
// special_points.csv: type,mode,alpha,tau_free,y_free,t_top,phi_top_deg
std::string special_points_csv(const continuation::BifurcationDiagram& d);
// shapes.csv: alpha,mode,s,x,y of every labelled point's shape, in the order of special_points.csv.
std::string shapes_csv(const continuation::BifurcationDiagram& d);

// Extra data drawn over the diagram: files written beside it and gnuplot plot clauses.
struct DiagramOverlay {
  std::vector<output::DataFile> data;
  std::vector<std::string> plots;
};

// y_free against alpha, one curve per mode, branch and labelled points marked. The figure carries
// branches.csv and special_points.csv as its data.
output::Figure diagram_figure(const continuation::BifurcationDiagram& d, bool log_alpha, const std::string& name,
                              const DiagramOverlay& overlay = {});
// The chain shapes at the labelled points, one panel per labelled alpha (data: shapes.csv).
output::Figure shapes_figure(const continuation::BifurcationDiagram& d);

// The normal form y_free = c_n sqrt(d) (1 + d_n d), d = alpha - alpha_n, beside each mode's branch near its
// branch point (shooting/NormalForm.hpp): onset_law.csv (mode,alpha,y_free_law) and one dashed curve per
// mode, from alpha_n to where |d_n d| reaches 0.1 (there the law's next term is of order 1e-2), or alpha_max.
DiagramOverlay onset_overlay(const continuation::BifurcationDiagram& d);

struct DiagramFiles {
  bool shapes = false;     // the shapes figure too (labels were requested)
  bool log_alpha = false;  // logarithmic alpha axis
  bool onset = false;      // the onset laws drawn over the diagram (onset_overlay)
};

// The diagram figure ("diagram") and, if asked, the shapes figure, with their data, rendered into `dir`;
// returns the names of the files written (output::written_files: no PNG that was not drawn).
std::vector<std::string> write_diagram(const std::filesystem::path& dir, const continuation::BifurcationDiagram& d,
                                       const DiagramFiles& files);

// "diagram: N branches (...), P points, B BP, F LP, U UZ in T s; wrote OUT/{...}" and a newline: `written`
// as write_diagram returned it.
std::string diagram_summary(const continuation::BifurcationDiagram& d, double seconds, const std::string& out,
                            const std::vector<std::string>& written);

}  // namespace helicoseir::report
