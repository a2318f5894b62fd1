#include "dynamics/RotatingChain.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "common/Errors.hpp"

namespace helicoseir::dynamics {

RotatingChain::RotatingChain(const ancf::CableModel<2>& model, double damping) : model_(model), damping_(damping) {
  if (!(damping >= 0.0) || !std::isfinite(damping)) {
    std::ostringstream m;
    m << "damping gamma = " << damping << " is out of range: it must be finite and >= 0 (1/time)";
    throw InputError(m.str());
  }
}

Eigen::ArrayXd RotatingChain::error_weights() const {
  // Free coordinate i is component (i + 2) mod 4 of its node's {x, y, x', y'}: the top position is fixed.
  Eigen::ArrayXd w(dof());
  for (int i = 0; i < dof(); ++i) w[i] = (i + 2) % 4 < 2 ? 1.0 : 0.0;
  return w;
}

double free_end_radius(const ancf::CableModel<2>& model, const Vector& q) { return model.free_end_position(q)[1]; }

int shape_mode(const ancf::CableModel<2>& model, const Vector& q, double tiny) {
  const double threshold = tiny * model.parameters().length;
  int changes = 0;
  int last_sign = 0;
  for (const auto& p : model.centerline(q, 8)) {
    if (std::abs(p[1]) <= threshold) continue;
    const int sign = p[1] > 0.0 ? 1 : -1;
    if (last_sign != 0 && sign != last_sign) ++changes;
    last_sign = sign;
  }
  return 1 + changes;
}

double fit_growth_rate(const std::vector<double>& t, const std::vector<double>& amplitude, double lower,
                       double upper) {
  double n = 0.0, st = 0.0, sl = 0.0, stt = 0.0, stl = 0.0;
  for (std::size_t k = 0; k < t.size() && k < amplitude.size(); ++k) {
    const double a = std::abs(amplitude[k]);
    if (a > upper) break;
    if (a < lower) continue;
    const double l = std::log(a);
    n += 1.0;
    st += t[k];
    sl += l;
    stt += t[k] * t[k];
    stl += t[k] * l;
  }
  if (n < 5.0) return std::numeric_limits<double>::quiet_NaN();
  return (n * stl - st * sl) / (n * stt - st * st);
}

double predicted_growth_rate(double lambda, double damping) {
  return 0.5 * (-damping + std::sqrt(damping * damping - 4.0 * lambda));
}

}  // namespace helicoseir::dynamics
