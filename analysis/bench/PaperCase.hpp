#pragma once
// The case every micro-benchmark runs on, the paper's third form (alpha = 40.8, mode 3), and the
// shared in-process baseline, one bare shot of the shooting solver at that equilibrium.
#include "Baseline.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::bench {

inline constexpr double kAlpha = 40.8;
inline constexpr int kMode = 3;

inline const shooting::ShootingSolver& solver() {
  static const shooting::ShootingSolver s;
  return s;
}

// With the shape sampled at 201 points, enough to seed the ANCF models.
inline const shooting::Equilibrium& third_form() {
  static const shooting::Equilibrium e = solver().solve(kAlpha, kMode);
  return e;
}

inline double one_shot() { return solver().shoot(third_form().tau_free, kAlpha).residual; }

}  // namespace helicoseir::bench
