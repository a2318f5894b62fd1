#pragma once
// JSON and CSV forms of the single results the commands print (an equilibrium, its nodes, its shape, the
// critical values), with 15 significant digits.
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "common/Scales.hpp"
#include "linear/BesselLinearization.hpp"
#include "shooting/Nodes.hpp"
#include "shooting/NormalForm.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::report {

nlohmann::ordered_json to_json(const shooting::Equilibrium& e);
// SI values of an equilibrium for the given scales (lengths in m, tension per unit mu in m^2/s^2).
nlohmann::ordered_json to_si_json(const shooting::Equilibrium& e, const PhysicalScales& scales);
// Adds "nodes" (the zeros of y from the top) and "subchains" (the part below each node) to `j`.
void add_nodes_json(nlohmann::ordered_json& j, const shooting::NodeStructure& nodes);
// The text form of a command's JSON: a table of two aligned columns, key and value, with the JSON's keys
// (nested ones with dots: si.omega_rad_s), numbers as the CSVs write them, lists comma separated, and each
// object of a list (a subchain) in a row of its own.
std::string text_table(const nlohmann::ordered_json& j);
// s,x,y,phi,tension
void write_shape_csv(std::ostream& out, const shooting::Equilibrium& e);
// Dumps JSON with two-space indent, every non-integer number written by format_number (15 significant
// digits, the form of every CSV), and a trailing newline.
std::string dump(const nlohmann::ordered_json& j);

// A critical value and, for the modes the tool traces (alpha_n <= kMaxAlpha), its pitchfork coefficients.
struct CriticalRow {
  linear::CriticalValue value;
  std::optional<shooting::PitchforkCoefficients> pitchfork;
};
std::vector<CriticalRow> critical_rows(const std::vector<linear::CriticalValue>& table);
// [{mode, j0, alpha, omega, a2, onset_coefficient, onset_correction}], null where there is no pitchfork.
nlohmann::ordered_json to_json(const std::vector<CriticalRow>& rows);
// mode,j0,alpha,omega_rad_s,a2,onset_coefficient,onset_correction with empty fields for null.
std::string critical_csv(const std::vector<CriticalRow>& rows);

}  // namespace helicoseir::report
