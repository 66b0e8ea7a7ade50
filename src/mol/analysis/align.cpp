#include "tessera/mol/analysis/align.hpp"

#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "tessera/core/status.hpp"

namespace tessera::mol {
namespace {

template <class F>
void for_selection(std::size_t n, std::span<const std::uint32_t> sel, F&& f) {
  if (sel.empty()) {
    for (std::size_t i = 0; i < n; ++i) f(i);
  } else {
    for (std::uint32_t i : sel) f(std::size_t(i));
  }
}

void check(std::span<const glm::vec3> a, std::span<const glm::vec3> b, std::span<const std::uint32_t> sel) {
  if (a.size() != b.size())
    throw Error(StatusCode::invalid_input, "fit: " + std::to_string(a.size()) + " atoms against a reference of " +
                                               std::to_string(b.size()));
  for (std::uint32_t i : sel)
    if (i >= a.size()) throw Error(StatusCode::invalid_input, "fit: selection index " + std::to_string(i) + " out of range");
  if (a.empty() || (sel.empty() && a.empty())) throw Error(StatusCode::invalid_input, "fit: no atoms");
}

}  // namespace

glm::vec3 RigidTransform::apply(const glm::vec3& p) const {
  return glm::vec3(rotation * (glm::dvec3(p) - from_center) + to_center);
}

KabschResult kabsch_fit(const KabschInput& input, const KabschParams& params, Progress&) {
  KabschResult result;
  result.status = capture_status([&] { check(input.mobile, input.reference, params.selection); });
  if (!result.status.ok()) return result;
  const std::span<const glm::vec3> mobile = input.mobile, reference = input.reference;
  const std::span<const std::uint32_t> selection = params.selection;
  const std::size_t count = selection.empty() ? mobile.size() : selection.size();
  Eigen::Vector3d cm = Eigen::Vector3d::Zero(), cr = Eigen::Vector3d::Zero();
  for_selection(mobile.size(), selection, [&](std::size_t i) {
    cm += Eigen::Vector3d(mobile[i].x, mobile[i].y, mobile[i].z);
    cr += Eigen::Vector3d(reference[i].x, reference[i].y, reference[i].z);
  });
  cm /= double(count);
  cr /= double(count);
  // Covariance H = sum (m - cm)(r - cr)^T; R = V diag(1,1,d) U^T from H = U S V^T.
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for_selection(mobile.size(), selection, [&](std::size_t i) {
    Eigen::Vector3d m = Eigen::Vector3d(mobile[i].x, mobile[i].y, mobile[i].z) - cm;
    Eigen::Vector3d r = Eigen::Vector3d(reference[i].x, reference[i].y, reference[i].z) - cr;
    h += m * r.transpose();
  });
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double d = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  Eigen::Matrix3d corr = Eigen::Matrix3d::Identity();
  corr(2, 2) = d;
  Eigen::Matrix3d rot = svd.matrixV() * corr * svd.matrixU().transpose();
  // Residual measured directly (not from the singular values) to avoid cancellation.
  double e = 0;
  for_selection(mobile.size(), selection, [&](std::size_t i) {
    Eigen::Vector3d m = rot * (Eigen::Vector3d(mobile[i].x, mobile[i].y, mobile[i].z) - cm);
    Eigen::Vector3d r = Eigen::Vector3d(reference[i].x, reference[i].y, reference[i].z) - cr;
    e += (m - r).squaredNorm();
  });

  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) result.transform.rotation[c][r] = rot(r, c);  // glm is column-major
  result.transform.from_center = glm::dvec3(cm.x(), cm.y(), cm.z());
  result.transform.to_center = glm::dvec3(cr.x(), cr.y(), cr.z());
  result.rmsd = std::sqrt(e / double(count));
  return result;
}

double rmsd_no_fit(std::span<const glm::vec3> a, std::span<const glm::vec3> b, std::span<const std::uint32_t> selection) {
  check(a, b, selection);
  double sum = 0;
  std::size_t count = 0;
  for_selection(a.size(), selection, [&](std::size_t i) {
    glm::dvec3 d = glm::dvec3(a[i]) - glm::dvec3(b[i]);
    sum += d.x * d.x + d.y * d.y + d.z * d.z;
    ++count;
  });
  return std::sqrt(sum / double(count));
}

void apply_transform(const RigidTransform& t, std::span<glm::vec3> positions) {
  for (auto& p : positions) p = t.apply(p);
}

KabschResult fit_frames(const Frame& mobile, const Frame& reference, std::span<const std::uint32_t> selection) {
  KabschResult fit = kabsch_fit({mobile.positions, reference.positions}, {selection});
  throw_if_failed(fit.status);
  return fit;
}

double FrameAligner::operator()(Frame& frame) const {
  KabschResult fit = kabsch_fit({frame.positions, reference_}, {selection_});
  throw_if_failed(fit.status);
  apply_transform(fit.transform, frame.positions);
  return fit.rmsd;
}

}  // namespace tessera::mol
