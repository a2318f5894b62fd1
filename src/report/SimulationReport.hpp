#pragma once
// The files of a `simulate` run, built from its result: summary.json, history.csv, trajectory.csv,
// frames.png/svg (the paper's Figs. 4 and 5), history.png/svg and animation.gif. The chain's positions come
// from the model the run integrated (dynamics::ChainSimulation::model).
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dynamics/Simulation.hpp"
#include "output/Figure.hpp"
#include "dynamics/SpatialSimulation.hpp"
#include "chain/PaperCases.hpp"

namespace helicoseir::report {

struct SimulationReportSettings {
  double frame_interval = 0.05;  // s between the overlaid positions of frames.png
  bool gif = true;               // animation.gif
};

// The paper's case `c` (its chain at rest in form c.mode, damped by the paper's gamma) over `duration` s.
dynamics::ChainSimulationOptions paper_simulation(const chain::PaperCase& c, double duration);

// The results of a planar run (summary.json), no timings: identical runs write identical bytes.
nlohmann::ordered_json simulation_summary(const dynamics::ChainSimulationOptions& run,
                                          const dynamics::ChainSimulation& result);

// The timings of a run, kept apart from its results (timing.json): they differ between identical runs.
nlohmann::ordered_json timing_summary(double duration, double wall_seconds, double setup_seconds);

// The results of a run in space (summary.json): the planar keys that apply, the linear prediction of the
// gyroscopic spectrum, the measured growth with its fit window, the energy drift; no timings.
nlohmann::ordered_json spatial_summary(const dynamics::SpatialSimulationOptions& options,
                                       const dynamics::SpatialSimulation& result);
// t_s,x_free_m,y_free_m,z_free_m,radius_free_m,energy_J,distance (from the start form's orbit, / l).
std::string spatial_history_csv(const dynamics::SpatialSimulation& result);

// t_s,x_free_m,y_free_m,energy_J,unstable_amplitude: one row per sample.
std::string history_csv(const dynamics::ChainSimulation& result);

// The kept configurations a file shows: every `every`-th, `frames` of them, `interval` s apart, and, when
// that is coarser than `wanted_interval` because of `limit`, a note saying so (the limits keep files and
// memory bounded on long runs).
struct Thinned {
  std::size_t every = 1;
  std::size_t frames = 0;
  double interval = 0.0;
  std::string note;  // empty when the file shows what was asked for
};
// Result: dynamics::ChainSimulation or dynamics::SpatialSimulation.
template <class Result>
Thinned thin(const Result& result, double sample_interval, const std::string& file, double wanted_interval,
             std::size_t limit);

struct SimulationFiles {
  nlohmann::ordered_json summary;  // as written to summary.json
  std::vector<std::string> notes;  // of the files thinned beyond what was asked for
  std::vector<std::string> written;  // the names of the files written (no figure that was not drawn)
  // Records the figures rendered into `dir` (output::render) and, if given, the animation.
  void add_figures(const std::filesystem::path& dir, const std::vector<output::Figure>& figures);
  void add_animation(const std::filesystem::path& dir, const output::Figure& animation, int delay);
};
// Writes summary.json, timing.json, trajectory.csv, frames.*, history.* and (with settings.gif) animation.gif into
// `dir`.
SimulationFiles write_simulation_outputs(const std::filesystem::path& dir, const dynamics::ChainSimulationOptions& run,
                                         const dynamics::ChainSimulation& result,
                                         const SimulationReportSettings& settings);

// Writes summary.json, timing.json, trajectory.csv (t_s,p_m,x_m,y_m,z_m), frames.* (side views over the
// transient), top_view.*, history.* and (with settings.gif) animation.gif into `dir`.
SimulationFiles write_spatial_outputs(const std::filesystem::path& dir, const dynamics::SpatialSimulationOptions& options,
                                      const dynamics::SpatialSimulation& result, const SimulationReportSettings& settings);

// reproduce's runs in space: the gyroscopically stabilized form 2 (omega = 12 rad/s, 20 s) and form 2 in its
// flutter window (alpha = 20, 36 s), undamped, into out/simulation3d_stable and out/simulation3d_flutter;
// returns report.md's section.
std::string space_simulation_section(const std::filesystem::path& out, const shooting::ShootingOptions& shooting);

}  // namespace helicoseir::report
