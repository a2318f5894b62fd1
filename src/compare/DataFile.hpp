#pragma once
// Published or measured points to hold against the model, as CSV:
//   source,mode,alpha,quantity,value[,uncertainty]
// - source: who reported the value (free text, quoted with "..." if it contains commas or quotes);
// - mode: the equilibrium mode, 1 <= n <= kMaxMode (common/Limits.hpp);
// - alpha: omega^2 l / g, 0 < alpha <= kMaxAlpha; empty for quantity alpha_critical;
// - quantity: tau_free, y_free, x_free, t_top, phi_top_deg, top_tension (as in branches.csv) or
//   alpha_critical (the branch point of mode n);
// - value: finite number in the unit of that column; uncertainty: empty or > 0, same unit.
// Numbers follow the command line's decimal rule (common/DecimalText.hpp: no hex, 010 is 10).
// The header line is required; blank lines (empty or only spaces and tabs) and lines starting with '#'
// are ignored. Parsing is strict: any other deviation is an InputError naming the file, the line and
// the field.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace helicoseir::compare {

enum class Quantity { TauFree, YFree, XFree, TTop, PhiTopDeg, TopTension, AlphaCritical };

std::string quantity_name(Quantity q);

struct DataPoint {
  int line = 0;                // 1-based line in the file
  std::string source;
  int mode = 0;
  std::optional<double> alpha;  // absent for alpha_critical
  Quantity quantity = Quantity::YFree;
  double value = 0.0;
  std::optional<double> uncertainty;
};

// `name` is used in messages ("FILE line N: ...").
std::vector<DataPoint> parse_data(std::string_view text, const std::string& name);
std::vector<DataPoint> read_data_file(const std::filesystem::path& path);

}  // namespace helicoseir::compare
