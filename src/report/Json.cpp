#include "report/Json.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>

#include "common/Format.hpp"
#include "common/Limits.hpp"
#include "report/TextTable.hpp"

namespace helicoseir::report {

namespace {

using Coefficient = double shooting::PitchforkCoefficients::*;

nlohmann::ordered_json rounded_or_null(const CriticalRow& row, Coefficient field) {
  return row.pitchfork ? nlohmann::ordered_json(round_significant((*row.pitchfork).*field)) : nlohmann::ordered_json();
}

std::string number_or_empty(const CriticalRow& row, Coefficient field) {
  return row.pitchfork ? format_number((*row.pitchfork).*field) : std::string();
}

}  // namespace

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

void add_nodes_json(nlohmann::ordered_json& j, const shooting::NodeStructure& nodes) {
  j["nodes"] = nlohmann::ordered_json::array();
  j["subchains"] = nlohmann::ordered_json::array();
  for (const double s : nodes.nodes) j["nodes"].push_back(round_significant(s));
  for (const shooting::Subchain& part : nodes.subchains) {
    j["subchains"].push_back({{"node", round_significant(part.node)},
                              {"length", round_significant(part.length)},
                              {"alpha", round_significant(part.alpha)},
                              {"mode", part.mode}});
  }
}

namespace {

// One value as the CSVs write it: numbers by format_number, text as it is, "-" for null.
std::string value_text(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "-";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return format_number(v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  // An array of values: comma separated; of objects (the subchains): "name value" pairs.
  std::string text;
  for (const auto& [key, element] : v.items()) {
    if (!text.empty()) text += ", ";
    text += v.is_object() ? key + " " + value_text(element) : value_text(element);
  }
  return text.empty() ? "none" : text;
}

// The rows of `j`: a nested object's keys with dots (si.omega_rad_s, as docs/formats.md names them), each
// object of an array in a row of its own (subchains[1], from 1).
void add_rows(const nlohmann::ordered_json& j, const std::string& prefix, std::vector<std::vector<std::string>>& rows) {
  for (const auto& [key, value] : j.items()) {
    if (value.is_object()) {
      add_rows(value, prefix + key + ".", rows);
    } else if (value.is_array() && !value.empty() && value.front().is_object()) {
      for (std::size_t k = 0; k < value.size(); ++k) {
        rows.push_back({prefix + key + "[" + std::to_string(k + 1) + "]", value_text(value[k])});
      }
    } else {
      rows.push_back({prefix + key, value_text(value)});
    }
  }
}

}  // namespace

std::string text_table(const nlohmann::ordered_json& j) {
  std::vector<std::vector<std::string>> rows;
  add_rows(j, "", rows);
  return aligned(rows, Values::Left);
}

void write_shape_csv(std::ostream& out, const shooting::Equilibrium& e) {
  out << "s,x,y,phi,tension\n";
  for (const auto& p : e.shape) {
    out << format_number(p.s) << ',' << format_number(p.x) << ',' << format_number(p.y) << ','
        << format_number(p.phi) << ',' << format_number(p.tension) << '\n';
  }
}

namespace {

// nlohmann's float printing (Grisu2) is not always the shortest round-trip form: 2.40482555769577, already
// rounded to 15 digits, comes out as 2.4048255576957702. Every non-integer number token outside a string is
// therefore written again by format_number, the formatter of every CSV.
std::string with_numbers_formatted(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out.push_back(c);
      if (c == '\\') out.push_back(text[++i]);
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    if (c != '-' && !std::isdigit(static_cast<unsigned char>(c))) {
      out.push_back(c);
      continue;
    }
    const std::size_t end = std::min(text.find_first_not_of("0123456789+-.eE", i), text.size());
    const std::string token = text.substr(i, end - i);
    out += token.find_first_of(".eE") == std::string::npos ? token : format_number(std::strtod(token.c_str(), nullptr));
    i = end - 1;
  }
  return out;
}

}  // namespace

std::string dump(const nlohmann::ordered_json& j) { return with_numbers_formatted(j.dump(2)) + "\n"; }

std::vector<CriticalRow> critical_rows(const std::vector<linear::CriticalValue>& table) {
  std::vector<CriticalRow> rows;
  for (const auto& c : table) {
    rows.push_back({c, c.alpha <= kMaxAlpha ? std::optional(shooting::pitchfork_coefficients(c.mode)) : std::nullopt});
  }
  return rows;
}

nlohmann::ordered_json to_json(const std::vector<CriticalRow>& rows) {
  using P = shooting::PitchforkCoefficients;
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const CriticalRow& row : rows) {
    const linear::CriticalValue& c = row.value;
    j.push_back({{"mode", c.mode}, {"j0", round_significant(c.j0)}, {"alpha", round_significant(c.alpha)},
                 {"omega", round_significant(c.omega)}, {"a2", rounded_or_null(row, &P::a2)},
                 {"onset_coefficient", rounded_or_null(row, &P::onset_coefficient)},
                 {"onset_correction", rounded_or_null(row, &P::onset_correction)}});
  }
  return j;
}

std::string critical_csv(const std::vector<CriticalRow>& rows) {
  using P = shooting::PitchforkCoefficients;
  std::ostringstream out;
  out << "mode,j0,alpha,omega_rad_s,a2,onset_coefficient,onset_correction\n";
  for (const CriticalRow& row : rows) {
    const linear::CriticalValue& c = row.value;
    out << c.mode << ',' << format_number(c.j0) << ',' << format_number(c.alpha) << ',' << format_number(c.omega)
        << ',' << number_or_empty(row, &P::a2) << ',' << number_or_empty(row, &P::onset_coefficient) << ','
        << number_or_empty(row, &P::onset_correction) << '\n';
  }
  return out.str();
}

}  // namespace helicoseir::report
