#include "gyroscopic/GyroscopicSweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "ancf/StabilitySweep.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Limits.hpp"
#include "gyroscopic/ModelFamily.hpp"
#include "shooting/ContinuumReference.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::gyroscopic {

namespace {

bool unstable(const GyroscopicSpectrum& s) { return s.verdict != Verdict::Stable; }

// The imaginary parts of the listed eigenvalues on the axis with Krein signature `sign`, up to `cutoff`.
std::vector<double> frequencies(const GyroscopicSpectrum& s, int sign, double cutoff) {
  std::vector<double> out;
  for (std::size_t k = 0; k < s.eigenvalues.size(); ++k) {
    if (s.krein[k] == sign && s.eigenvalues[k].imag() <= cutoff) out.push_back(s.eigenvalues[k].imag());
  }
  std::sort(out.begin(), out.end());
  return out;
}

double highest_listed(const GyroscopicSpectrum& s) {
  double top = 0.0;
  for (auto l : s.eigenvalues) top = std::max(top, l.imag());
  return top;
}

// Whether a window could hide between two stable states: a pair of opposite Krein signature has crossed,
// i.e. the k-th positive and the j-th negative frequency (each set sorted, its k-th member continuous in
// alpha) changed order. Where two such eigenvalues meet they either pass (the crossing) or collide and
// leave the axis together, returning to it in the crossed order: a window contains the crossing. Only the
// members both listings hold are compared (the lowest of each sign).
bool may_hide_window(const GyroscopicSpectrum& a, const GyroscopicSpectrum& b) {
  const double cutoff = std::min(highest_listed(a), highest_listed(b));
  std::vector<double> pa = frequencies(a, 1, cutoff), na = frequencies(a, -1, cutoff);
  std::vector<double> pb = frequencies(b, 1, cutoff), nb = frequencies(b, -1, cutoff);
  const std::size_t positive = std::min(pa.size(), pb.size()), negative = std::min(na.size(), nb.size());
  for (std::size_t k = 0; k < positive; ++k) {
    for (std::size_t j = 0; j < negative; ++j) {
      if ((pa[k] > na[j]) != (pb[k] > nb[j])) return true;
    }
  }
  return false;
}

// The edges' test function (GyroscopicSweep.hpp): positive on a stable state, negative on an unstable one.
double edge_function(const GyroscopicSpectrum& s) {
  if (unstable(s)) return -s.max_real_part * s.max_real_part;
  double nearest = s.eigenvalues.empty() ? 1.0 : std::abs(s.eigenvalues.front());
  for (std::size_t k = 0; k + 1 < s.eigenvalues.size(); ++k) {
    for (std::size_t j = k + 1; j < s.eigenvalues.size(); ++j) {
      if (s.krein[k] * s.krein[j] < 0) nearest = std::min(nearest, 0.5 * std::abs(s.eigenvalues[k].imag() - s.eigenvalues[j].imag()));
    }
  }
  return nearest * nearest;
}

struct Entry {
  GyroscopicSample sample;
  Eigen::VectorXd planar_q;  // the start of the neighbours' statics
};

// Parabolic steps toward each window's largest growth (the growth is smooth inside a window; three or four
// steps bring the vertex within the edge tolerance).
constexpr int kMaximizationSteps = 6;

// One branch on the discretization `Family` (ModelFamily.hpp).
template <class Family>
class BranchSweep {
  using Planar = typename Family::Planar;
  using Spatial = typename Family::Spatial;

 public:
  BranchSweep(int mode, const GyroscopicSweepOptions& options)
      : mode_(mode),
        options_(options),
        solver_(options.analysis.shooting),
        pairs_reversed_(frequency_pairs_reversed(options.analysis, mode, options.model)) {
    branch_.mode = mode;
  }

  GyroscopicBranch run() {
    if (mode_ > 0 && !shooting::ContinuumReference().mode_exists(mode_, options_.alpha_max)) return finish();
    branch_.alpha_start = mode_ == 0 ? 0.0 : branch_start();
    sample_uniformly();
    if (entries_.empty()) return finish();
    sample_near_the_branch_point();
    refine_all();
    locate_all_edges();
    collect_windows();
    for (int step = 0; step < kMaximizationSteps; ++step) {
      if (!maximize_growth()) break;
      collect_windows();
    }
    return finish();
  }

 private:
  void sample_uniformly() {
    ancf::SweepOptions planar;
    planar.modes = {mode_};
    planar.alpha_max = options_.alpha_max;
    planar.points = std::clamp(static_cast<int>(std::ceil((options_.alpha_max - branch_.alpha_start) / options_.step)), 1, 10000);
    planar.analysis = options_.analysis;
    const ancf::BranchStability sweep = ancf::sweep_stability(planar_at(branch_.alpha_start), planar).front();
    for (const ancf::SweepFailure& f : sweep.failures) {
      branch_.failures.push_back({f.alpha, f.kind == ancf::SweepFailure::Kind::ModeAbsent ? StateFailure::ModeAbsent : StateFailure::Statics, f.reason});
    }
    for (const ancf::EquilibriumStability& p : sweep.points) add_planar(p);
  }

  // Where the model's mode-n branch starts: at its own branch point alpha_n^h (ancf::discrete_branch_point,
  // off the continuum alpha_n by the mesh and EA: 400 beads put mode 4's at 34.7432, 0.0169 below alpha_4,
  // the ANCF cable's lie above it), but not below alpha_n, where the statics have no continuum seed.
  double branch_start() {
    const double critical = shooting::ContinuumReference().critical_alpha(mode_);
    return std::max(critical, ancf::discrete_branch_point(planar_at(critical), mode_, options_.analysis));
  }

  // The uniform samples start a step above alpha_n, and the refinement works between samples: a window
  // between the branch point and the first sample would be missed. One state half the narrowest window
  // above the branch's start lies inside any window that wide opening there, and the refinement between
  // it and the first sample watches the rest.
  void sample_near_the_branch_point() {
    if (mode_ == 0) return;
    const double alpha = branch_.alpha_start + 0.5 * options_.narrowest_window;
    if (alpha < entries_.begin()->first) add_state(alpha);
  }

  Spatial spatial_at(double alpha) {
    if (!spatial_) spatial_ = std::make_unique<Spatial>(make_family_model<Spatial>(alpha, options_.analysis));
    return ancf::model_at(*spatial_, alpha);
  }
  Planar planar_at(double alpha) {
    if (!planar_) planar_ = std::make_unique<Planar>(make_family_model<Planar>(alpha, options_.analysis));
    return ancf::model_at(*planar_, alpha);
  }

  // The spectrum in space of a planar equilibrium, under the model's alpha (omega^2 of its omega, which may
  // differ from the alpha asked for in the last bit); nullopt (and a recorded failure) when it fails.
  std::optional<double> add_planar(const ancf::EquilibriumStability& p) {
    GyroscopicOptions spectrum = options_.spectrum;
    spectrum.eigenvectors = false;
    Entry entry{{p.alpha, p.y_free, gyroscopic_spectrum(spatial_at(p.alpha), embedded_in_space(p.q), spectrum), {}}, p.q};
    if (!entry.sample.spectrum.converged()) {
      branch_.failures.push_back({p.alpha, StateFailure::Spectrum, entry.sample.spectrum.detail});
      return std::nullopt;
    }
    entry.sample.warnings = mesh_warnings(mode_, p.alpha, entry.sample.spectrum, p, pairs_reversed_);
    entries_.insert_or_assign(p.alpha, std::move(entry));
    return p.alpha;
  }

  // The start of a state's statics between the samples: the shape interpolated linearly in alpha between
  // its neighbours (next to a branch point the amplitude grows as sqrt(alpha - alpha_n^h), and the nearest
  // neighbour's shape alone is too far for Newton: mode 5 on 16 elements at 55.7659), or the nearest one's
  // beyond the last sample.
  Eigen::VectorXd interpolated_start(double alpha) const {
    const auto after = entries_.lower_bound(alpha);
    if (after == entries_.end()) return std::prev(after)->second.planar_q;
    if (after == entries_.begin() || after->first == alpha) return after->second.planar_q;
    const auto before = std::prev(after);
    const double t = (alpha - before->first) / (after->first - before->first);
    return (1.0 - t) * before->second.planar_q + t * after->second.planar_q;
  }

  // A state between the samples (the full analyze_mode when Newton does not converge from
  // interpolated_start).
  std::optional<double> add_state(double alpha) {
    try {
      const Planar model = planar_at(alpha);
      if (mode_ == 0) return add_planar(ancf::analyze_vertical(model, options_.analysis));
      const shooting::Equilibrium e = solver_.solve(alpha, mode_);
      try {
        return add_planar(ancf::analyze_equilibrium(model, e, options_.analysis, interpolated_start(alpha)));
      } catch (const ancf::DiscreteModeAbsent&) {
        throw;
      } catch (const ConvergenceError&) {
        return add_planar(ancf::analyze_mode(model, alpha, mode_, options_.analysis));
      }
    } catch (const ancf::DiscreteModeAbsent& absent) {
      branch_.failures.push_back({alpha, StateFailure::ModeAbsent, absent.what()});
      return std::nullopt;
    } catch (const ConvergenceError& failure) {
      branch_.failures.push_back({alpha, StateFailure::Statics, failure.what()});
      return std::nullopt;
    }
  }

  const GyroscopicSpectrum& at(double alpha) const { return entries_.at(alpha).sample.spectrum; }

  // The slope of edge_function on the interval beyond `alpha`, on the side away from `other` (0 at the
  // branch's ends).
  double outer_slope(double alpha, double other) const {
    const auto it = entries_.find(alpha);
    const auto beyond = alpha < other ? (it == entries_.begin() ? entries_.end() : std::prev(it)) : std::next(it);
    if (beyond == entries_.end()) return 0.0;
    return (edge_function(at(alpha)) - edge_function(beyond->second.sample.spectrum)) / (alpha - beyond->first);
  }

  // Whether the verdict may change (twice) between neighbours a < b of the same verdict: an opposite-Krein
  // pair crossed (may_hide_window), or edge_function, continued linearly from either end with the slope of
  // the interval beyond that end, changes sign before the other end. The second catches what returns to
  // the ends' order: a pair that closes in, collides and separates again (a window between stable
  // samples), a growth that falls to zero and rises (a stable island between unstable ones).
  bool may_change_between(double a, double b) const {
    if (at(a).verdict != at(b).verdict) return false;
    if (!unstable(at(a)) && may_hide_window(at(a), at(b))) return true;
    const double fa = edge_function(at(a)), fb = edge_function(at(b)), width = b - a;
    return (fa + outer_slope(a, b) * width) * fa <= 0.0 || (fb - outer_slope(b, a) * width) * fb <= 0.0;
  }

  void refine(double a, double b) {
    if (b - a <= 0.5 * options_.narrowest_window || !may_change_between(a, b)) return;
    ++branch_.refined_states;
    const std::optional<double> middle = add_state(0.5 * (a + b));
    if (!middle) return;
    refine(a, *middle);
    refine(*middle, b);
  }

  void refine_all() {
    std::vector<double> uniform;
    for (const auto& [alpha, entry] : entries_) uniform.push_back(alpha);
    for (std::size_t k = 0; k + 1 < uniform.size(); ++k) refine(uniform[k], uniform[k + 1]);
  }

  // Safeguarded secant (Illinois) on edge_function between a and b, whose verdicts differ, until the
  // bracket is narrower than the tolerance. A step within half the tolerance of an end is pushed to half
  // the tolerance from it, so that a converged secant closes the bracket on its next step.
  void locate_edge(double a, double b) {
    const double tolerance = options_.edge_tolerance;
    double fa = edge_function(at(a)), fb = edge_function(at(b));
    int kept = 0;  // +1: a kept last step, -1: b kept
    double width_before = 2.0 * (b - a);
    while (b - a > tolerance) {
      // Bisection after a step that did not halve the bracket (a test function that is not smooth,
      // e.g. its nearest pair changing, cannot then stall the secant).
      const bool bisect = b - a > 0.5 * width_before;
      width_before = b - a;
      double x = !bisect && fa != fb ? b - fb * (b - a) / (fb - fa) : 0.5 * (a + b);
      if (!(x > a && x < b)) x = 0.5 * (a + b);
      x = std::clamp(x, a + 0.5 * tolerance, b - 0.5 * tolerance);
      ++branch_.edge_states;
      const std::optional<double> key = add_state(x);
      if (!key || *key <= a || *key >= b) return;
      x = *key;
      const double fx = edge_function(at(x));
      if (at(x).verdict == at(a).verdict) {
        a = x;
        fa = fx;
        if (kept == -1) fb *= 0.5;
        kept = -1;
      } else {
        b = x;
        fb = fx;
        if (kept == 1) fa *= 0.5;
        kept = 1;
      }
    }
  }

  void locate_all_edges() {
    std::vector<std::pair<double, double>> changes;
    for (auto it = entries_.begin(); std::next(it) != entries_.end(); ++it) {
      if (it->second.sample.spectrum.verdict != std::next(it)->second.sample.spectrum.verdict) {
        changes.emplace_back(it->first, std::next(it)->first);
      }
    }
    for (auto [a, b] : changes) locate_edge(a, b);
  }

  void collect_windows() {
    branch_.windows.clear();
    FlutterWindow* open = nullptr;
    double previous = 0.0;
    for (const auto& [alpha, entry] : entries_) {
      const GyroscopicSpectrum& s = entry.sample.spectrum;
      const bool flutter = s.verdict == Verdict::Flutter;
      if (flutter && open == nullptr) {
        branch_.windows.push_back({});
        open = &branch_.windows.back();
        open->mode = mode_;
        open->open_start = alpha == entries_.begin()->first;
        open->alpha_start = open->open_start ? alpha : 0.5 * (previous + alpha);
      }
      if (!flutter && open != nullptr) {
        open->alpha_end = 0.5 * (previous + alpha);
        open = nullptr;
      }
      if (flutter && s.growth_rate > open->max_growth) {
        open->max_growth = s.growth_rate;
        open->alpha_at_max = alpha;
        open->frequency = s.frequency;
      }
      previous = alpha;
    }
    if (open != nullptr) {
      open->alpha_end = previous;
      open->open_end = true;
    }
  }

  // One more state per window at the vertex of the parabola through its largest growth and its neighbours;
  // false when no window needed one.
  bool maximize_growth() {
    bool added = false;
    for (const FlutterWindow& w : std::vector<FlutterWindow>(branch_.windows)) {
      const auto peak = entries_.find(w.alpha_at_max);
      if (peak == entries_.begin() || std::next(peak) == entries_.end()) continue;
      const auto left = std::prev(peak), right = std::next(peak);
      const double x0 = left->first, x1 = peak->first, x2 = right->first;
      const double y0 = left->second.sample.spectrum.growth_rate, y1 = w.max_growth, y2 = right->second.sample.spectrum.growth_rate;
      const double denominator = (x0 - x1) * (y0 - y2) - (x0 - x2) * (y0 - y1);
      if (denominator == 0.0) continue;
      const double vertex = x0 - 0.5 * ((x0 - x1) * (x0 - x1) * (y0 - y2) - (x0 - x2) * (x0 - x2) * (y0 - y1)) / denominator;
      if (!(vertex > x0 && vertex < x2) || std::abs(vertex - x1) < 0.5 * options_.edge_tolerance) continue;
      ++branch_.edge_states;
      added = add_state(vertex).has_value() || added;
    }
    return added;
  }

  GyroscopicBranch finish() {
    for (auto& [alpha, entry] : entries_) branch_.samples.push_back(std::move(entry.sample));
    std::sort(branch_.failures.begin(), branch_.failures.end(), [](const BranchFailure& x, const BranchFailure& y) { return x.alpha < y.alpha; });
    branch_.status = branch_.failures.empty() ? BranchStatus::Converged : BranchStatus::Failed;
    return std::move(branch_);
  }

  int mode_;
  const GyroscopicSweepOptions& options_;
  shooting::ShootingSolver solver_;
  bool pairs_reversed_;  // frequency_pairs_reversed: the same for every state of the branch
  std::unique_ptr<Planar> planar_;
  std::unique_ptr<Spatial> spatial_;
  std::map<double, Entry> entries_;
  GyroscopicBranch branch_;
};

int thread_count(const GyroscopicSweepOptions& options, std::size_t branches) {
  const int wanted = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(wanted, static_cast<int>(branches)));
}

}  // namespace

void GyroscopicSweepOptions::validate() const {
  const auto refuse = [](const std::string& name, double value, const std::string& range) {
    throw InputError(name + " = " + format_number(value) + " is out of range: use " + range);
  };
  if (modes.empty()) throw InputError("no modes selected: give at least one mode (0 = the vertical state)");
  for (int m : modes) {
    if (m < 0 || m > kMaxMode) refuse("mode", m, "0 to " + std::to_string(kMaxMode));
  }
  if (!(alpha_max > 0.0 && alpha_max <= kMaxAlpha)) refuse("alpha max", alpha_max, "0 < alpha max <= 1e4");
  if (!(step > 0.0 && step <= alpha_max)) refuse("step", step, "0 < step <= alpha max");
  if (!(narrowest_window > 0.0 && narrowest_window <= step)) refuse("narrowest window", narrowest_window, "0 < narrowest window <= step");
  if (!(edge_tolerance >= 1e-10 && edge_tolerance <= narrowest_window)) {
    refuse("edge tolerance", edge_tolerance, "1e-10 <= edge tolerance <= narrowest window");
  }
  if (threads < 0 || threads > 1024) refuse("threads", threads, "0 (all cores) to 1024");
  analysis.validate();
  spectrum.validate();
}

std::vector<FlutterWindow> GyroscopicSweep::windows() const {
  std::vector<FlutterWindow> all;
  for (const GyroscopicBranch& b : branches) all.insert(all.end(), b.windows.begin(), b.windows.end());
  return all;
}

GyroscopicSweep gyroscopic_sweep(const GyroscopicSweepOptions& options) {
  options.validate();
  GyroscopicSweep out;
  out.branches.resize(options.modes.size());
  std::vector<std::exception_ptr> errors(options.modes.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k = next++; k < options.modes.size(); k = next++) {
      try {
        out.branches[k] = with_model_family(options.model, [&](auto family) {
          return BranchSweep<decltype(family)>(options.modes[k], options).run();
        });
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < thread_count(options, options.modes.size()); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return out;
}

}  // namespace helicoseir::gyroscopic
