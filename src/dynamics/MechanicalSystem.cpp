#include "dynamics/MechanicalSystem.hpp"

namespace helicoseir::dynamics {

double kinetic_energy(const MechanicalSystem& system, const Vector& v) {
  return 0.5 * v.dot(system.mass() * v);
}

double total_energy(const MechanicalSystem& system, const State& state) {
  return kinetic_energy(system, state.v) + system.potential_energy(state.q);
}

}  // namespace helicoseir::dynamics
