#pragma once
// Embedded Runge-Kutta-Fehlberg 4(5) with adaptive step size (thesis §1.2.2, eqs. 1.40-1.43):
// the 4th-order solution eta of eq. 1.40 is propagated, the 5th-order eta-bar of eq. 1.41 only
// estimates its local error tau (eq. 1.42), and the next step is h * (eps / tau)^(1/5) (eq. 1.43,
// p = 4) times a safety factor. A step with tau > eps is rejected and retried with the smaller h.
// After every accepted step a hook may change the state (relaxation projects onto constraints
// there) or stop the integration.
#include <Eigen/Core>
#include <functional>
#include <limits>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"

namespace tessera {

struct Rkf45Params {
  double tolerance = 1e-6;     // eps of eq. 1.43: bound on the max-norm of tau per step, state units
  double initial_step = 1e-3;  // first h tried, time units
  double min_step = 1e-12;     // below this the integration gives up (Status invalid_input)
  double max_step = std::numeric_limits<double>::infinity();  // upper bound on h, time units
  double safety = 0.9;         // factor on the step of eq. 1.43, so an accepted step is rarely followed by a reject
  double max_growth = 5.0;     // h grows at most by this factor per step
  double max_shrink = 0.1;     // h shrinks at most to this fraction per step
  long long max_steps = 1000000;  // accepted + rejected steps before giving up
};

struct Rkf45Result {
  double t = 0;               // time reached
  double last_step = 0;       // h of the last accepted step
  double next_step = 0;       // h eq. 1.43 proposes for the step after it
  double max_error = 0;       // largest tau of an accepted step
  int accepted_count = 0;
  int rejected_count = 0;
  int rhs_evaluation_count = 0;
  bool stopped = false;       // the after-step hook asked to stop before t_end
  Status status;              // ok, cancelled, or invalid_input (step underflow, non-finite state, step budget)
};

/// dy/dt = f(t, y): writes f into `dydt` (already sized like y).
using Rkf45Rhs = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt)>;
/// Called after every accepted step with the new t and state (which it may change, e.g. project)
/// and the step just taken; returns false to stop.
using Rkf45AfterStep = std::function<bool(double t, Eigen::VectorXd& y, double h)>;

/// Integrates y from t0 to t_end in place. Cancel is checked once per step.
Rkf45Result integrate_rkf45(const Rkf45Rhs& f, double t0, double t_end, Eigen::VectorXd& y,
                            const Rkf45Params& params = {}, const Rkf45AfterStep& after_step = {},
                            Progress& progress = Progress::none());

}  // namespace tessera
