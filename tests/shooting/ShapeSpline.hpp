#pragma once
// Cubic-spline view of a sampled shape, so tests can differentiate and integrate the returned samples
// independently of the integrator that produced them.
#include <gsl/gsl_spline.h>

#include <functional>
#include <vector>

#include "shooting/ShootingSolver.hpp"

namespace helicoseir::shooting::testing {

class ShapeSpline {
 public:
  ShapeSpline(const std::vector<ShapeSample>& shape, const std::function<double(const ShapeSample&)>& field) {
    std::vector<double> s, v;
    for (const auto& p : shape) {
      s.push_back(p.s);
      v.push_back(field(p));
    }
    spline_ = gsl_spline_alloc(gsl_interp_cspline, s.size());
    gsl_spline_init(spline_, s.data(), v.data(), s.size());
    accel_ = gsl_interp_accel_alloc();
  }
  ShapeSpline(const ShapeSpline&) = delete;
  ShapeSpline& operator=(const ShapeSpline&) = delete;
  ~ShapeSpline() {
    gsl_interp_accel_free(accel_);
    gsl_spline_free(spline_);
  }
  double operator()(double s) const { return gsl_spline_eval(spline_, s, accel_); }
  double derivative(double s) const { return gsl_spline_eval_deriv(spline_, s, accel_); }
  double integral(double a, double b) const { return gsl_spline_eval_integ(spline_, a, b, accel_); }

 private:
  gsl_spline* spline_;
  gsl_interp_accel* accel_;
};

}  // namespace helicoseir::shooting::testing
