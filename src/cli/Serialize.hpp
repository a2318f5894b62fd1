#pragma once
// JSON and CSV forms of the stages' results, with 15 significant digits.
#include <nlohmann/json.hpp>
#include <ostream>

#include "common/Scales.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::cli {

nlohmann::ordered_json to_json(const shooting::Equilibrium& e);
// SI values of an equilibrium for the given scales (lengths in m, tension per unit mu in m^2/s^2).
nlohmann::ordered_json to_si_json(const shooting::Equilibrium& e, const PhysicalScales& scales);
void write_shape_csv(std::ostream& out, const shooting::Equilibrium& e);
// Dumps JSON with two-space indent and a trailing newline.
std::string dump(const nlohmann::ordered_json& j);

}  // namespace helicoseir::cli
