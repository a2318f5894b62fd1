#pragma once
// The free end z = 0 is a regular singular point of z tau'' + 2 tau' + alpha f(tau) = 0, f = tau/sqrt(1+tau^2).
// The bounded solution is analytic there: tau = sum a_k z^k with a_0 = tau0 free and
// a_{k+1} = -alpha [f(tau)]_k / ((k+1)(k+2)). The series carries the derivatives with respect to
// (tau0, alpha) exactly, so the shooting Jacobian needs no differencing from the very first step.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

namespace helicoseir::shooting {

using Jet = Eigen::AutoDiffScalar<Eigen::Vector2d>;  // value and d/d(tau0, alpha)

struct SeriesStart {
  Jet tau;    // tau(z0)
  Jet slope;  // tau'(z0)
  double depth;  // integral_0^z0 cos(phi) dz: depth of the free end below the point at z0
};

class FreeEndSeries {
 public:
  FreeEndSeries(double tau0, double alpha, int order);
  SeriesStart at(double z) const;
  const std::vector<Jet>& coefficients() const { return a_; }

 private:
  std::vector<Jet> a_;    // tau = sum a_k z^k
  std::vector<Jet> cos_;  // cos(phi) = (1 + tau^2)^(-1/2) = sum w_k z^k
};

}  // namespace helicoseir::shooting
