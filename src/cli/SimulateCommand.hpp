#pragma once
// `helicoseir simulate`: the damped rotating-frame dynamics of the ANCF chain started at an equilibrium
// form (paper section 4, Figs. 4 and 5); its files are built in report/SimulationReport.
#include <string>

#include "cli/PhysicalInput.hpp"
#include "chain/PaperCases.hpp"

namespace helicoseir::cli {

// The defaults are the paper's chain.
struct SimulateOptions {
  PhysicalInput input;          // --alpha or --omega (rad/s), --length (m), --gravity (m/s^2)
  int mode = 2;                 // start form
  double time = 3.0;            // s
  double damping = chain::kPaperChain.damping;  // gamma, 1/s
  int elements = 32;
  double perturb = 0.0;         // fraction of l along the most unstable eigenvector; 0: the paper's start
  double density = chain::kPaperChain.density;  // mu, kg/m
  double ea = chain::kPaperChain.axial_stiffness;  // N
  double frame_interval = 0.05; // s between the overlaid positions of frames.png
  bool gif = true;              // animation.gif
  std::string out = "simulation";
  bool quiet = false;
};

// Validates, writes summary.json, history.csv, trajectory.csv, frames.png/svg, history.png/svg and
// animation.gif into options.out; returns the exit code.
int run_simulate(const SimulateOptions& options);

}  // namespace helicoseir::cli
