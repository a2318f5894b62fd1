#include "compare/Comparison.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Limits.hpp"
#include "shooting/ContinuumReference.hpp"

namespace helicoseir::compare {

namespace {

using continuation::SpecialType;

double quantity_of(const shooting::Equilibrium& e, Quantity q) {
  switch (q) {
    case Quantity::TauFree: return e.tau_free;
    case Quantity::YFree: return e.y_free;
    case Quantity::XFree: return e.x_free;
    case Quantity::TTop: return e.t_top;
    case Quantity::PhiTopDeg: return e.phi_top_deg;
    case Quantity::TopTension: return e.top_tension;
    case Quantity::AlphaCritical: return e.alpha;
  }
  return 0.0;
}

// The diagram's equilibrium that models a data point: a branch point or the labelled point at its alpha.
const shooting::Equilibrium& model_equilibrium(const continuation::BifurcationDiagram& d, const DataPoint& p,
                                               const std::string& name) {
  const SpecialType wanted = p.alpha ? SpecialType::Label : SpecialType::BranchPoint;
  for (const auto& s : d.special_points) {
    if (s.type == wanted && s.mode == p.mode && (!p.alpha || s.equilibrium.alpha == *p.alpha)) return s.equilibrium;
  }
  throw ConvergenceError(name + " line " + std::to_string(p.line) + ": the diagram has no point for mode " +
                         std::to_string(p.mode) + " at this row's alpha");
}

std::string optional_number(const std::optional<double>& v) { return v ? format_number(*v) : ""; }

// Quotes a field when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

continuation::DiagramSettings settings_for(const std::vector<DataPoint>& data, const std::string& name) {
  const shooting::ContinuumReference continuum;
  continuation::DiagramSettings s;
  s.first_mode = 1;
  s.last_mode = 1;
  std::set<double> labels;
  for (const DataPoint& p : data) {
    s.last_mode = std::max(s.last_mode, p.mode);
    if (!p.alpha) continue;
    if (!continuum.mode_exists(p.mode, *p.alpha)) {
      const double critical = continuum.critical_alpha(p.mode);
      std::ostringstream msg;
      msg.precision(15);
      msg << name << " line " << p.line << ": mode " << p.mode << " does not exist at alpha = " << *p.alpha
          << ": it needs alpha > alpha_" << p.mode << " = " << critical;
      throw InputError(msg.str());
    }
    labels.insert(*p.alpha);
  }
  s.labels.assign(labels.begin(), labels.end());
  // Far enough beyond the last branch point that the highest mode's branch is drawn.
  const double beyond_last = 1.25 * continuum.critical_alpha(s.last_mode);
  s.alpha_max = std::min(kMaxAlpha, std::max(beyond_last, labels.empty() ? 0.0 : *labels.rbegin()));
  return s;
}

Comparison compare(const std::vector<DataPoint>& data, const std::string& name,
                   const continuation::DiagramProgress& progress) {
  Comparison c{continuation::compute_diagram(settings_for(data, name), progress), {}};
  for (const DataPoint& p : data) {
    Residual r;
    r.data = p;
    r.model = quantity_of(model_equilibrium(c.diagram, p, name), p.quantity);
    r.residual = p.value - r.model;
    if (r.model != 0.0) r.relative = r.residual / std::abs(r.model);
    if (p.uncertainty) r.in_uncertainty = r.residual / *p.uncertainty;
    c.residuals.push_back(r);
  }
  return c;
}

std::string residuals_csv(const std::vector<Residual>& residuals) {
  std::ostringstream out;
  out << "line,source,mode,alpha,quantity,value,uncertainty,model,residual,relative_residual,"
         "residual_in_uncertainty\n";
  for (const Residual& r : residuals) {
    const DataPoint& p = r.data;
    out << p.line << ',' << csv_field(p.source) << ',' << p.mode << ',' << optional_number(p.alpha) << ','
        << quantity_name(p.quantity) << ',' << format_number(p.value) << ',' << optional_number(p.uncertainty)
        << ',' << format_number(r.model) << ',' << format_number(r.residual) << ',' << optional_number(r.relative)
        << ',' << optional_number(r.in_uncertainty) << '\n';
  }
  return out.str();
}

}  // namespace helicoseir::compare
