#include "dynamics/RotatingChain.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "ancf/CableModel.hpp"
#include "common/Errors.hpp"

namespace helicoseir::dynamics {

double checked_damping(double damping) {
  if (!(damping >= 0.0) || !std::isfinite(damping)) {
    std::ostringstream m;
    m << "damping gamma = " << damping << " is out of range: it must be finite and >= 0 (1/time)";
    throw InputError(m.str());
  }
  return damping;
}

template <ancf::DiscreteChainModel Model>
int shape_mode(const Model& model, const Vector& q, double tiny) {
  const double threshold = tiny * model.chain().length;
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

template int shape_mode(const ancf::CableModel<2>&, const Vector&, double);
template int shape_mode(const ancf::CableModel<3>&, const Vector&, double);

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
