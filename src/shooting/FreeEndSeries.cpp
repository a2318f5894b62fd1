#include "shooting/FreeEndSeries.hpp"

namespace helicoseir::shooting {

FreeEndSeries::FreeEndSeries(double tau0, double alpha, int order) {
  const Jet a0(tau0, 2, 0);
  const Jet al(alpha, 2, 1);
  a_.assign(order + 1, Jet(0.0, Eigen::Vector2d::Zero()));
  cos_.assign(order, Jet(0.0, Eigen::Vector2d::Zero()));
  std::vector<Jet> u(order, Jet(0.0, Eigen::Vector2d::Zero()));  // 1 + tau^2
  a_[0] = a0;
  for (int k = 0; k < order; ++k) {
    Jet uk = k == 0 ? Jet(1.0, Eigen::Vector2d::Zero()) : Jet(0.0, Eigen::Vector2d::Zero());
    for (int j = 0; j <= k; ++j) uk += a_[j] * a_[k - j];
    u[k] = uk;
    if (k == 0) {
      cos_[0] = 1.0 / sqrt(u[0]);
    } else {
      // w = u^p with p = -1/2: k u_0 w_k = sum_{j=1..k} (p j - (k - j)) u_j w_{k-j}
      Jet acc(0.0, Eigen::Vector2d::Zero());
      for (int j = 1; j <= k; ++j) acc += (-0.5 * j - (k - j)) * u[j] * cos_[k - j];
      cos_[k] = acc / (k * u[0]);
    }
    Jet fk(0.0, Eigen::Vector2d::Zero());
    for (int j = 0; j <= k; ++j) fk += a_[j] * cos_[k - j];
    a_[k + 1] = -al * fk / double((k + 1) * (k + 2));
  }
}

SeriesStart FreeEndSeries::at(double z) const {
  Jet tau(0.0, Eigen::Vector2d::Zero());
  Jet slope(0.0, Eigen::Vector2d::Zero());
  // Horner's rule for tau and its z-derivative together.
  for (int k = static_cast<int>(a_.size()) - 1; k >= 0; --k) {
    slope = slope * z + tau;
    tau = tau * z + a_[k];
  }
  double depth = 0.0;
  for (int k = static_cast<int>(cos_.size()) - 1; k >= 0; --k) depth = depth * z + cos_[k].value() / (k + 1);
  return {tau, slope, depth * z};
}

}  // namespace helicoseir::shooting
