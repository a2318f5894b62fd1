#pragma once
// The paper's chain and its two simulated cases (Yoo, Dmitrochenko and Pogorelov, section 4), in one place
// for the stability sweep, the simulation and the reproduction. The paper states the rotation rate in rad/s.
#include "chain/ChainProperties.hpp"
#include "common/Scales.hpp"

namespace helicoseir::chain {

// l = 1 m, g = 9.81 m/s^2, E = 1e10 Pa, gamma = 10 1/s. The paper leaves density and cross-section open; we
// take steel, rho = 7850 kg/m^3, and A = 1e-5 m^2: mu = 0.0785 kg/m, EA = 1e5 N, EA / (mu g l) = 1.30e5.
struct PaperChain {
  double length = 1.0;
  double gravity = 9.81;
  double density = 0.0785;        // kg/m
  double axial_stiffness = 1e5;   // N
  double damping = 10.0;  // 1/s

  PhysicalScales scales() const { return {.length = length, .gravity = gravity}; }
  // The chain turning at omega (rad/s), in SI.
  ChainProperties properties(double omega) const {
    ChainProperties p;
    p.length = length;
    p.density = density;
    p.axial_stiffness = axial_stiffness;
    p.gravity = gravity;
    p.omega = omega;
    return p;
  }
};
inline constexpr PaperChain kPaperChain;

struct PaperCase {
  int mode;
  double omega;  // rad/s

  double alpha() const { return kPaperChain.scales().alpha_from_omega(omega); }  // omega^2 l / g
};
// Form 2 at omega = 12 rad/s (alpha = 14.6789), form 3 at omega = 20 rad/s (alpha = 40.7747).
inline constexpr PaperCase kPaperCases[] = {{2, 12.0}, {3, 20.0}};

}  // namespace helicoseir::chain
