#include "ancf/StabilitySweep.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "common/Errors.hpp"
#include "linear/BesselLinearization.hpp"

namespace helicoseir::ancf {

namespace {

constexpr int kMaxMode = 50;

double alpha_at(const BranchStability& b, double alpha_max, int i, int points) {
  return b.alpha_start + (alpha_max - b.alpha_start) * static_cast<double>(i) / points;
}

// The mode-n equilibrium at alpha, from the previous one's free-end slope when there is one.
shooting::Equilibrium shoot(const shooting::ShootingSolver& solver, double alpha, int mode,
                            const shooting::Equilibrium* previous) {
  if (previous != nullptr) {
    try {
      shooting::Equilibrium e = solver.refine(alpha, previous->tau_free * alpha / previous->alpha);
      if (e.mode == mode) return e;
    } catch (const ConvergenceError&) {
      // fall through to the bracketing solve
    }
  }
  return solver.solve(alpha, mode);
}

void sweep_branch(BranchStability& branch, const SweepOptions& options,
                  const std::function<void(const std::string&)>& progress) {
  const shooting::ShootingSolver solver;
  shooting::Equilibrium previous;
  Eigen::VectorXd previous_start;
  for (int i = 1; i <= options.points; ++i) {
    const double alpha = alpha_at(branch, options.alpha_max, i, options.points);
    if (progress) {
      std::ostringstream msg;
      msg << "stability: mode " << branch.mode << ", alpha " << alpha << " (" << i << "/" << options.points << ")";
      progress(msg.str());
    }
    if (branch.mode == 0) {
      branch.points.push_back(analyze_vertical(alpha, options.analysis));
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const shooting::Equilibrium e = shoot(solver, alpha, branch.mode, i > 1 ? &previous : nullptr);
    branch.shooting_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const CableModel<2> model = make_model(alpha, options.analysis);
    const Eigen::VectorXd start = model.from_equilibrium(e);
    if (i == 1) {
      branch.points.push_back(analyze_equilibrium(e, options.analysis, start));
    } else {
      const Eigen::VectorXd moved = branch.points.back().q + (start - previous_start);
      try {
        branch.points.push_back(analyze_equilibrium(e, options.analysis, moved));
      } catch (const ConvergenceError&) {
        branch.points.push_back(analyze_equilibrium(e, options.analysis, start));
      }
    }
    previous = e;
    previous_start = start;
  }
}

}  // namespace

void SweepOptions::validate() const {
  if (modes.empty()) throw InputError("no modes selected: give at least one mode (0 = the vertical state)");
  for (int m : modes) {
    if (m < 0 || m > kMaxMode) {
      throw InputError("mode " + std::to_string(m) + " is out of range: use 0 to " + std::to_string(kMaxMode));
    }
  }
  if (!(alpha_max > 0.0) || !std::isfinite(alpha_max) || alpha_max > 1e4) {
    std::ostringstream msg;
    msg << "alpha max = " << alpha_max << " is out of range: use 0 < alpha max <= 1e4";
    throw InputError(msg.str());
  }
  if (points < 1 || points > 10000) {
    throw InputError("points = " + std::to_string(points) + " is out of range: use 1 to 10000");
  }
  analysis.validate();
}

std::vector<BranchStability> sweep_stability(const SweepOptions& options,
                                             const std::function<void(const std::string&)>& progress) {
  options.validate();
  std::vector<BranchStability> branches;
  for (int mode : options.modes) {
    BranchStability branch;
    branch.mode = mode;
    branch.alpha_start = mode == 0 ? 0.0 : linear::critical_alpha(mode);
    if (branch.alpha_start < options.alpha_max) sweep_branch(branch, options, progress);
    branches.push_back(std::move(branch));
  }
  return branches;
}

}  // namespace helicoseir::ancf
