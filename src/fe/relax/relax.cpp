// ODE relaxation (thesis §2.3.2): eq. 2.7 forces, the system 2.9 from 2.10, RKF4(5) steps and the
// constraints after each accepted step. The state is scaled to mean edge lengths around the
// centre of the moving nodes, so tolerance and convergence do not depend on the model's units.
#include "tessera/fe/relax/relax.hpp"

#include <algorithm>
#include <cmath>

#include "relax_scope.hpp"
#include "tessera/core/parallel.hpp"
#include "tessera/core/rkf45.hpp"

namespace tessera::fe {

namespace {

using relax_detail::Neighbours;
using relax_detail::Scope;

constexpr double kSqrt2 = 1.4142135623730951;
// Nodes per thread below which a loop stays on the calling thread: starting threads costs more.
constexpr std::size_t kMinChunk = 4096;
// Convergence is judged on how far nodes got over this much simulated time, s, not on their
// speed: a node chattering between two faces of a kink, or held at a bend, keeps a speed while
// going nowhere. Long enough for forces to show as motion from rest.
constexpr double kDriftWindow = 1.0;

class Relaxer {
 public:
  Relaxer(const FeModel& model, const Scope& scope, SurfaceConstraint& constraint, const RelaxParams& params)
      : scope_(scope), constraint_(constraint), params_(params), nb_(relax_detail::build_neighbours(model, scope)) {
    const auto pos = model.node_positions();
    m_ = scope.movable.size();
    scale_ = scope.mean_edge_length > 0 ? scope.mean_edge_length : 1.0;
    for (std::int32_t v : scope.movable) centre_ += pos[v];
    centre_ /= double(m_);
    // Neighbour slots: a movable node reads the state, a fixed one its constant position.
    std::vector<std::int32_t> fixed_slot(model.node_count(), -1);
    slots_.resize(nb_.nodes.size());
    for (std::size_t k = 0; k < nb_.nodes.size(); ++k) {
      const std::int32_t v = nb_.nodes[k];
      if (scope.index_of[v] >= 0) {
        slots_[k] = scope.index_of[v];
        continue;
      }
      if (fixed_slot[v] < 0) {
        fixed_slot[v] = std::int32_t(fixed_.size());
        fixed_.push_back(to_state(pos[v]));
      }
      slots_[k] = std::int32_t(m_) + fixed_slot[v];
    }
    // Each spring once, for the small-model path of rhs(): a movable pair from its lower end.
    for (std::size_t i = 0; i < m_; ++i)
      for (std::int32_t k = nb_.offsets[i]; k < nb_.offsets[i + 1]; ++k)
        if (std::size_t(slots_[k]) > i) springs_.push_back({std::int32_t(i), slots_[k], nb_.diagonal[k] != 0});
  }

  Eigen::VectorXd initial_state(const FeModel& model) const {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(Eigen::Index(6 * m_));  // eq. 2.10: xi0 = v, zeta0 = 0
    for (std::size_t i = 0; i < m_; ++i) {
      const glm::dvec3 p = to_state(model.node_position(std::size_t(scope_.movable[i])));
      y[3 * i] = p.x, y[3 * i + 1] = p.y, y[3 * i + 2] = p.z;
    }
    return y;
  }

  // Eq. 2.9: xi' = zeta, zeta' = c1 F_s(xi) - gamma zeta, F_s of eq. 2.7.
  void rhs(const Eigen::VectorXd& y, Eigen::VectorXd& d) const {
    const double* xi = y.data();
    const double* zeta = y.data() + 3 * m_;
    double* dxi = d.data();
    double* dzeta = d.data() + 3 * m_;
    const double c1 = params_.spring_constant, gamma = params_.damping;
    if (m_ < 2 * kMinChunk) {  // one thread either way: each spring once, both ends at a time
      spring_forces(xi);
      for (std::size_t i = 0; i < 3 * m_; ++i) dxi[i] = zeta[i], dzeta[i] = c1 * force_[i] - gamma * zeta[i];
      return;
    }
    l0_.resize(m_);
    lengths_.resize(slots_.size());
    parallel_chunks(m_, kMinChunk, std::size_t(params_.threads), [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) l0_[i] = rest_length(i, {xi[3 * i], xi[3 * i + 1], xi[3 * i + 2]}, xi);
    });
    parallel_chunks(m_, kMinChunk, std::size_t(params_.threads), [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) {
        const glm::dvec3 v(xi[3 * i], xi[3 * i + 1], xi[3 * i + 2]);
        const glm::dvec3 f = c1 * spring_force(i, v, xi);
        for (int c = 0; c < 3; ++c) {
          dxi[3 * i + c] = zeta[3 * i + c];
          dzeta[3 * i + c] = f[c] - gamma * zeta[3 * i + c];
        }
      }
    });
  }

  // After an accepted step: positions onto their constraints, velocities tangent to them.
  void constrain(Eigen::VectorXd& y) {
    double* xi = y.data();
    double* zeta = y.data() + 3 * m_;
    parallel_chunks(m_, kMinChunk, std::size_t(params_.threads), [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) {
        glm::dvec3 vel(zeta[3 * i], zeta[3 * i + 1], zeta[3 * i + 2]);
        const glm::dvec3 p = constraint_.project(std::size_t(scope_.slot[i]), to_model({xi[3 * i], xi[3 * i + 1], xi[3 * i + 2]}), &vel);
        const glm::dvec3 s = to_state(p);
        for (int c = 0; c < 3; ++c) xi[3 * i + c] = s[c], zeta[3 * i + c] = vel[c];
      }
    });
  }

  // The largest distance a node covered since the last window closed, per second; NaN while
  // the window is still open.
  double drift(const Eigen::VectorXd& y, double t) {
    if (window_start_.size() == 0) window_start_ = y.head(Eigen::Index(3 * m_)), window_t_ = 0;
    if (t - window_t_ < kDriftWindow) return std::nan("");
    double worst = 0;
    for (std::size_t i = 0; i < m_; ++i)
      worst = std::max(worst, (y.segment<3>(Eigen::Index(3 * i)) - window_start_.segment<3>(Eigen::Index(3 * i))).norm());
    worst /= t - window_t_;
    window_start_ = y.head(Eigen::Index(3 * m_)), window_t_ = t;
    return worst;
  }

  std::vector<glm::dvec3> positions(const Eigen::VectorXd& y) const {
    std::vector<glm::dvec3> out(m_);
    for (std::size_t i = 0; i < m_; ++i) out[i] = to_model({y[3 * i], y[3 * i + 1], y[3 * i + 2]});
    return out;
  }

 private:
  glm::dvec3 to_state(const glm::dvec3& p) const { return (p - centre_) / scale_; }
  glm::dvec3 to_model(const glm::dvec3& s) const { return centre_ + s * scale_; }
  glm::dvec3 at(std::int32_t slot, const double* xi) const {
    if (std::size_t(slot) < m_) return {xi[3 * slot], xi[3 * slot + 1], xi[3 * slot + 2]};
    return fixed_[std::size_t(slot) - m_];
  }

  // The rest length l0 of the node (thesis, before eq. 2.7): the mean length of its springs, the
  // diagonals divided by sqrt 2.
  // Keeps the spring lengths for spring_force.
  double rest_length(std::size_t i, const glm::dvec3& v, const double* xi) const {
    const std::int32_t b = nb_.offsets[i], e = nb_.offsets[i + 1];
    if (e == b) return 0;
    double sum = 0;
    for (std::int32_t k = b; k < e; ++k) {
      const double len = lengths_[std::size_t(k)] = glm::length(at(slots_[k], xi) - v);
      sum += nb_.diagonal[k] ? len / kSqrt2 : len;
    }
    return sum / double(e - b);
  }

  // The same forces as spring_force() for every node, spring by spring: lengths once per spring
  // instead of once per end, the force added to one end and taken from the other (equal and
  // opposite, as the shared rest length makes them). Summed in another order, so the bits may
  // differ from the per-node loop; which one runs depends on the node count only, never on the
  // thread count.
  void spring_forces(const double* xi) const {
    l0_.assign(m_, 0.0);
    force_.assign(3 * m_, 0.0);
    lengths_.resize(springs_.size());
    for (std::size_t s = 0; s < springs_.size(); ++s) {
      const Spring& sp = springs_[s];
      const double len = lengths_[s] = glm::length(at(sp.b, xi) - at(sp.a, xi));
      const double w = sp.diagonal ? len / kSqrt2 : len;
      l0_[std::size_t(sp.a)] += w;
      if (std::size_t(sp.b) < m_) l0_[std::size_t(sp.b)] += w;
    }
    for (std::size_t i = 0; i < m_; ++i) {
      const std::int32_t n = nb_.offsets[i + 1] - nb_.offsets[i];
      l0_[i] = n ? l0_[i] / double(n) : 0.0;
    }
    for (std::size_t s = 0; s < springs_.size(); ++s) {
      const Spring& sp = springs_[s];
      const double len = lengths_[s];
      if (!(len > 0)) continue;  // coincident ends: no direction
      const bool both = std::size_t(sp.b) < m_;
      const double l0 = both ? 0.5 * (l0_[std::size_t(sp.a)] + l0_[std::size_t(sp.b)]) : l0_[std::size_t(sp.a)];
      const double rest = sp.diagonal ? kSqrt2 * l0 : l0;
      const glm::dvec3 f = (at(sp.b, xi) - at(sp.a, xi)) * ((len - rest) / len);
      double* fa = &force_[3 * std::size_t(sp.a)];
      fa[0] += f.x, fa[1] += f.y, fa[2] += f.z;
      if (both) {
        double* fb = &force_[3 * std::size_t(sp.b)];
        fb[0] -= f.x, fb[1] -= f.y, fb[2] -= f.z;
      }
    }
  }

  // Eq. 2.7, with one rest length per spring: the mean of the l0 of its two ends (a fixed end
  // has none, so the moving end's), times sqrt 2 for a diagonal (the diagonal of a square of
  // side l0). Read literally, eq. 2.7 gives each end its own rest length; the two ends of a
  // spring then feel forces that are not equal and opposite, the field is not conservative,
  // and on a flat panel the mesh keeps flowing (W1000: nodes 250 mm from where they started
  // after 100 s, never converging). With the shared rest length it settles (docs/relax.md).
  glm::dvec3 spring_force(std::size_t i, const glm::dvec3& v, const double* xi) const {
    glm::dvec3 f(0);
    for (std::int32_t k = nb_.offsets[i]; k < nb_.offsets[i + 1]; ++k) {
      const glm::dvec3 d = at(slots_[k], xi) - v;
      const double len = lengths_[std::size_t(k)];
      if (!(len > 0)) continue;  // coincident neighbour: no direction
      const double l0 = std::size_t(slots_[k]) < m_ ? 0.5 * (l0_[i] + l0_[std::size_t(slots_[k])]) : l0_[i];
      const double rest = nb_.diagonal[k] ? kSqrt2 * l0 : l0;
      f += d * ((len - rest) / len);
    }
    return f;
  }

  const Scope& scope_;
  SurfaceConstraint& constraint_;
  const RelaxParams& params_;
  Neighbours nb_;
  std::size_t m_ = 0;
  double scale_ = 1;
  glm::dvec3 centre_{0.0};
  std::vector<std::int32_t> slots_;
  std::vector<glm::dvec3> fixed_;
  struct Spring {
    std::int32_t a, b;  // slots: a movable, b movable (a < b) or fixed
    bool diagonal;
  };
  std::vector<Spring> springs_;
  mutable std::vector<double> force_;    // per movable node x, y, z (small-model path)
  mutable std::vector<double> l0_;       // per movable node, from the state of the current rhs call
  mutable std::vector<double> lengths_;  // per neighbour slot (per spring on the small-model path), the same
  Eigen::VectorXd window_start_;
  double window_t_ = 0;
};

}  // namespace

RelaxResult relax(const FeModel& model, const FeatureResult& features, const RelaxParams& params, Progress& progress) {
  RelaxResult result;
  result.status = capture_status([&]() -> Status {
    if (!(params.spring_constant > 0) || !(params.damping >= 0) || !(params.tolerance > 0) || !(params.max_time >= 0) ||
        params.threads < 0)
      return Status::error(StatusCode::invalid_input, "relax: need spring_constant > 0, damping >= 0, tolerance > 0, max_time >= 0");
    Scope scope;
    std::future<relax_detail::QualityBefore> quality_before;
    std::unique_ptr<SurfaceConstraint> constraint;
    progress.set_stage("relax: set-up");
    Status s = relax_detail::build_scope(model, features, params.only_nodes, params.only_shells, scope, constraint);
    if (s.ok()) quality_before = relax_detail::measure_quality_before(model, params.profile);
    result.input = scope.input;
    if (!s.ok()) return s;
    Relaxer relaxer(model, scope, *constraint, params);
    Eigen::VectorXd y = relaxer.initial_state(model);
    Rkf45Params rk;
    rk.tolerance = params.tolerance;
    rk.initial_step = 0.1;
    rk.max_step = 1.0;  // a step beyond one time unit skips the projection the thesis does per step
    progress.set_stage("relax: integrating");
    const Rkf45Result r = integrate_rkf45([&](double, const Eigen::VectorXd& yy, Eigen::VectorXd& d) { relaxer.rhs(yy, d); },
                                          0.0, params.max_time, y, rk,
                                          [&](double t, Eigen::VectorXd& yy, double) {
                                            relaxer.constrain(yy);
                                            result.converged = relaxer.drift(yy, t) < params.convergence;  // NaN: not yet
                                            return !result.converged;
                                          },
                                          progress);
    result.steps_accepted_count = r.accepted_count;
    result.steps_rejected_count = r.rejected_count;
    result.rhs_evaluation_count = r.rhs_evaluation_count;
    result.simulated_time = r.t;
    if (!r.status.ok()) return r.status;
    progress.set_stage("relax: quality");
    relax_detail::finish(model, scope, *constraint, relaxer.positions(y), relax_detail::guard_of(params, scope), std::move(quality_before), result);
    return Status::success();
  });
  relax_detail::drop_positions_unless_ok(result);
  return result;
}

}  // namespace tessera::fe
