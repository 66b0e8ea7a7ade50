// The RKF4(5) stepper of thesis eqs. 1.40-1.43 against ODEs with closed-form solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tessera/core/rkf45.hpp"

using namespace tessera;

namespace {

// y' = -y, y(0) = 1: y = exp(-t).
void decay(double, const Eigen::VectorXd& y, Eigen::VectorXd& d) { d = -y; }

// x'' + 2 zeta w x' + w^2 x = 0 as a first-order system (eq. 1.31); x(0) = 1, x'(0) = 0.
constexpr double kW = 3.0, kZeta = 0.1;
void oscillator(double, const Eigen::VectorXd& y, Eigen::VectorXd& d) {
  d[0] = y[1];
  d[1] = -kW * kW * y[0] - 2 * kZeta * kW * y[1];
}
double oscillator_exact(double t) {
  const double wd = kW * std::sqrt(1 - kZeta * kZeta);
  return std::exp(-kZeta * kW * t) * (std::cos(wd * t) + kZeta * kW / wd * std::sin(wd * t));
}

double oscillator_error(double eps, Rkf45Result* out = nullptr) {
  Eigen::VectorXd y(2);
  y << 1, 0;
  Rkf45Params p;
  p.tolerance = eps;
  const Rkf45Result r = integrate_rkf45(oscillator, 0, 5, y, p);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  if (out) *out = r;
  return std::abs(y[0] - oscillator_exact(5));
}

}  // namespace

TEST(Rkf45, ExponentialDecayWithinTolerance) {
  for (double eps : {1e-4, 1e-6, 1e-8}) {
    Eigen::VectorXd y = Eigen::VectorXd::Constant(1, 1.0);
    Rkf45Params p;
    p.tolerance = eps;
    std::vector<double> errors;
    const Rkf45Result r = integrate_rkf45(decay, 0, 10, y, p, [&](double t, Eigen::VectorXd& s, double) {
      errors.push_back(std::abs(s[0] - std::exp(-t)));
      return true;
    });
    ASSERT_TRUE(r.status.ok());
    EXPECT_DOUBLE_EQ(r.t, 10.0);
    EXPECT_LE(r.max_error, eps);
    // The global error of a stable decay stays below the sum of the local errors.
    for (double e : errors) EXPECT_LE(e, eps * r.accepted_count);
    EXPECT_NEAR(y[0], std::exp(-10.0), 10 * eps);
  }
}

TEST(Rkf45, StepGrowsWhereTheSolutionIsSmooth) {
  Eigen::VectorXd y = Eigen::VectorXd::Constant(1, 1.0);
  std::vector<double> steps;
  Rkf45Params p;
  p.tolerance = 1e-8;
  integrate_rkf45(decay, 0, 20, y, p, [&](double, Eigen::VectorXd&, double h) {
    steps.push_back(h);
    return true;
  });
  ASSERT_GT(steps.size(), 10u);
  // exp(-t) flattens (its derivatives shrink), so eq. 1.43 keeps enlarging h.
  EXPECT_GT(steps[steps.size() - 2], 20 * steps[0]);
  for (std::size_t i = 1; i + 1 < steps.size(); ++i) EXPECT_GE(steps[i], steps[i - 1] * 0.999) << i;
}

TEST(Rkf45, RejectsAndShrinksATooLargeFirstStep) {
  Eigen::VectorXd y(2);
  y << 1, 0;
  Rkf45Params p;
  p.tolerance = 1e-7;
  p.initial_step = 2.0;  // larger than the oscillation period / 3
  std::vector<double> steps;
  const Rkf45Result r = integrate_rkf45(oscillator, 0, 5, y, p, [&](double, Eigen::VectorXd&, double h) {
    steps.push_back(h);
    return true;
  });
  ASSERT_TRUE(r.status.ok());
  EXPECT_GE(r.rejected_count, 1);
  EXPECT_LT(steps.front(), 0.5);
  EXPECT_LT(std::abs(y[0] - oscillator_exact(5)), 1e-5);
}

TEST(Rkf45, OscillatorErrorFollowsTheTolerance) {
  // Per-step control of a 4th-order method: steps ~ eps^(-1/5), global error ~ eps^(4/5).
  std::vector<double> eps, err;
  for (double e = 1e-5; e > 2e-9; e /= 2) {
    eps.push_back(e);
    err.push_back(oscillator_error(e));
  }
  for (std::size_t i = 0; i < eps.size(); ++i) EXPECT_LT(err[i], 50 * eps[i]) << eps[i];
  // Least-squares slope of log(err) over log(eps).
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < eps.size(); ++i) mx += std::log(eps[i]), my += std::log(err[i]);
  mx /= double(eps.size()), my /= double(eps.size());
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < eps.size(); ++i) {
    sxy += (std::log(eps[i]) - mx) * (std::log(err[i]) - my);
    sxx += (std::log(eps[i]) - mx) * (std::log(eps[i]) - mx);
  }
  const double slope = sxy / sxx;
  EXPECT_GT(slope, 0.6);
  EXPECT_LT(slope, 1.1);
  // And the number of steps grows like eps^(-1/5): 4096x tighter -> about 5x the steps.
  Rkf45Result loose, tight;
  oscillator_error(1e-5, &loose);
  oscillator_error(1e-5 / 4096, &tight);
  const double ratio = double(tight.accepted_count) / loose.accepted_count;
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 9.0);
}

TEST(Rkf45, HookProjectsAndStops) {
  Eigen::VectorXd y(2);
  y << 1, 0;
  int calls = 0;
  const Rkf45Result r = integrate_rkf45(oscillator, 0, 100, y, {}, [&](double, Eigen::VectorXd& s, double) {
    s[1] = 0;  // a constraint that kills the velocity
    return ++calls < 5;
  });
  EXPECT_TRUE(r.status.ok());
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.accepted_count, 5);
  EXPECT_EQ(y[1], 0.0);
}

TEST(Rkf45, CancelAndBadInputGiveAStatus) {
  Progress progress;
  progress.cancel();
  Eigen::VectorXd y = Eigen::VectorXd::Constant(1, 1.0);
  EXPECT_EQ(integrate_rkf45(decay, 0, 1, y, {}, {}, progress).status.code, StatusCode::cancelled);
  EXPECT_EQ(y[0], 1.0);
  y[0] = std::nan("");
  EXPECT_EQ(integrate_rkf45(decay, 0, 1, y).status.code, StatusCode::invalid_input);
  Eigen::VectorXd z = Eigen::VectorXd::Constant(1, 1.0);
  Rkf45Params p;
  p.tolerance = 0;
  EXPECT_EQ(integrate_rkf45(decay, 0, 1, z, p).status.code, StatusCode::invalid_input);
  // A blow-up (y' = y^2 from 1 explodes at t = 1) ends with a status, not a hang.
  auto blowup = [](double, const Eigen::VectorXd& s, Eigen::VectorXd& d) { d = s.array().square(); };
  const Rkf45Result r = integrate_rkf45(blowup, 0, 2, z);
  EXPECT_EQ(r.status.code, StatusCode::invalid_input);
  EXPECT_LT(r.t, 1.0);
}
