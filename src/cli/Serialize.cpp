#include "cli/Serialize.hpp"

#include "common/Format.hpp"

namespace helicoseir::cli {

nlohmann::ordered_json to_json(const shooting::Equilibrium& e) {
  nlohmann::ordered_json j;
  j["alpha"] = round_significant(e.alpha);
  j["mode"] = e.mode;
  j["tau_free"] = round_significant(e.tau_free);
  j["y_free"] = round_significant(e.y_free);
  j["x_free"] = round_significant(e.x_free);
  j["t_top"] = round_significant(e.t_top);
  j["phi_top_deg"] = round_significant(e.phi_top_deg);
  j["top_tension"] = round_significant(e.top_tension);
  j["residual"] = round_significant(e.residual);
  j["newton_iterations"] = e.newton_iterations;
  return j;
}

nlohmann::ordered_json to_si_json(const shooting::Equilibrium& e, const PhysicalScales& scales) {
  nlohmann::ordered_json j;
  j["length_m"] = round_significant(scales.length);
  j["gravity_m_s2"] = round_significant(scales.gravity);
  j["omega_rad_s"] = round_significant(scales.omega_from_alpha(e.alpha));
  j["y_free_m"] = round_significant(e.y_free * scales.length);
  j["x_free_m"] = round_significant(e.x_free * scales.length);
  j["top_tension_per_mu_m2_s2"] = round_significant(e.top_tension * scales.gravity * scales.length);
  return j;
}

void write_shape_csv(std::ostream& out, const shooting::Equilibrium& e) {
  out << "s,x,y,phi,tension\n";
  for (const auto& p : e.shape) {
    out << format_number(p.s) << ',' << format_number(p.x) << ',' << format_number(p.y) << ','
        << format_number(p.phi) << ',' << format_number(p.tension) << '\n';
  }
}

std::string dump(const nlohmann::ordered_json& j) { return j.dump(2) + "\n"; }

}  // namespace helicoseir::cli
