#include "tessera/core/rkf45.hpp"

#include <algorithm>
#include <cmath>

namespace tessera {

Rkf45Result integrate_rkf45(const Rkf45Rhs& f, double t0, double t_end, Eigen::VectorXd& y, const Rkf45Params& params,
                            const Rkf45AfterStep& after_step, Progress& progress) {
  Rkf45Result r;
  r.t = t0;
  r.status = capture_status([&]() -> Status {
    const double eps = params.tolerance;
    if (!(eps > 0) || !(params.initial_step > 0) || !(t_end >= t0))
      return Status::error(StatusCode::invalid_input, "rkf45: need tolerance > 0, initial_step > 0 and t_end >= t0");
    if (!y.allFinite()) return Status::error(StatusCode::invalid_input, "rkf45: the initial state is not finite");
    const Eigen::Index n = y.size();
    Eigen::VectorXd k1(n), k2(n), k3(n), k4(n), k5(n), k6(n), tmp(n), tau(n);
    double h = std::min({params.initial_step, params.max_step, t_end - t0});
    double t = t0;
    auto eval = [&](double tt, const Eigen::VectorXd& yy, Eigen::VectorXd& k) {
      f(tt, yy, k);
      ++r.rhs_evaluation_count;
    };
    eval(t, y, k1);
    long long steps = 0;
    while (t < t_end) {
      progress.check();
      if (++steps > params.max_steps)
        return Status::error(StatusCode::invalid_input, "rkf45: step budget exhausted before t_end");
      if (h < params.min_step) return Status::error(StatusCode::invalid_input, "rkf45: step size underflow");
      const bool last = t + h >= t_end;
      if (last) h = t_end - t;
      // Stages of eq. 1.40 and k6 of eq. 1.41.
      tmp = y + h * (2.0 / 9.0) * k1;
      eval(t + 2.0 / 9.0 * h, tmp, k2);
      tmp = y + h * (1.0 / 12.0 * k1 + 1.0 / 4.0 * k2);
      eval(t + h / 3.0, tmp, k3);
      tmp = y + h * (69.0 / 128.0 * k1 - 243.0 / 128.0 * k2 + 135.0 / 64.0 * k3);
      eval(t + 0.75 * h, tmp, k4);
      tmp = y + h * (-17.0 / 12.0 * k1 + 27.0 / 4.0 * k2 - 27.0 / 5.0 * k3 + 16.0 / 15.0 * k4);
      eval(t + h, tmp, k5);
      tmp = y + h * (65.0 / 432.0 * k1 - 5.0 / 16.0 * k2 + 13.0 / 16.0 * k3 + 4.0 / 27.0 * k4 + 5.0 / 144.0 * k5);
      eval(t + 5.0 / 6.0 * h, tmp, k6);
      // Eq. 1.42: |eta-bar - eta|, max-norm over the components.
      tau = (h / 300.0) * (-2.0 * k1 + 9.0 * k3 - 64.0 * k4 - 15.0 * k5 + 72.0 * k6);
      const double err = tau.lpNorm<Eigen::Infinity>();
      if (!std::isfinite(err)) {  // overflow in a stage: retry much smaller
        ++r.rejected_count;
        h *= params.max_shrink;
        continue;
      }
      // Eq. 1.43 with p = 4.
      const double factor = err > 0 ? params.safety * std::pow(eps / err, 0.2) : params.max_growth;
      const double h_new = std::min(params.max_step, h * std::clamp(factor, params.max_shrink, params.max_growth));
      if (err > eps) {
        ++r.rejected_count;
        h = h_new;
        continue;
      }
      y += h * (1.0 / 9.0 * k1 + 9.0 / 20.0 * k3 + 16.0 / 45.0 * k4 + 1.0 / 12.0 * k5);  // eta of eq. 1.40
      t = last ? t_end : t + h;
      ++r.accepted_count;
      r.last_step = h;
      r.next_step = h_new;
      r.max_error = std::max(r.max_error, err);
      r.t = t;
      if (t_end > t0) progress.report((t - t0) / (t_end - t0));
      if (after_step && !after_step(t, y, h)) {
        r.stopped = t < t_end;
        break;
      }
      if (!y.allFinite()) return Status::error(StatusCode::invalid_input, "rkf45: the state became non-finite");
      h = h_new;
      eval(t, y, k1);  // the hook may have changed y, so k1 is evaluated anew rather than reused
    }
    return Status::success();
  });
  return r;
}

}  // namespace tessera
