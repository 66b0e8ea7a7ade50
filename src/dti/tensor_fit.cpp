#include "tessera/dti/tensor_fit.hpp"

#include <Eigen/Dense>
#include <atomic>
#include <cmath>
#include <string>

#include "tessera/core/parallel.hpp"
#include "tessera/dti/tensor_math.hpp"

namespace tessera::dti {

std::vector<std::uint8_t> mask_from_scalar(const ScalarVolume& mask) {
  std::vector<std::uint8_t> out(mask.values.size());
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = mask.values[v] > 0.5f ? 1 : 0;
  return out;
}

namespace {

Status check_input(const DwiVolume& dwi, const TensorFitParams& params) {
  const std::size_t n = dwi.grid.voxel_count();
  const auto count = std::to_string(dwi.volume_count);
  auto fail = [](std::string m) { return Status::error(StatusCode::invalid_input, std::move(m)); };
  if (dwi.volume_count < 7) return fail(std::string("a tensor needs at least 7 volumes, the DWI has ").append(count));
  if (dwi.bvals.size() != std::size_t(dwi.volume_count)) {
    std::string m = "bvals: ";
    m.append(std::to_string(dwi.bvals.size())).append(" values for ").append(count).append(" volumes");
    return fail(std::move(m));
  }
  if (dwi.bvecs.size() != std::size_t(dwi.volume_count)) {
    std::string m = "bvecs: ";
    m.append(std::to_string(dwi.bvecs.size())).append(" vectors for ").append(count).append(" volumes");
    return fail(std::move(m));
  }
  if (dwi.signal.size() != n * std::size_t(dwi.volume_count)) {
    std::string m = "signal: ";
    m.append(std::to_string(dwi.signal.size())).append(" values, expected voxels x volumes = ");
    m.append(std::to_string(n * std::size_t(dwi.volume_count)));
    return fail(std::move(m));
  }
  if (!params.mask.empty() && params.mask.size() != n) {
    std::string m = "mask: ";
    m.append(std::to_string(params.mask.size())).append(" voxels, the DWI has ").append(std::to_string(n));
    return fail(std::move(m));
  }
  return Status::success();
}

}  // namespace

TensorFitResult fit_tensors(const DwiVolume& dwi, const TensorFitParams& params, Progress& progress) {
  TensorFitResult result;
  result.status = check_input(dwi, params);
  if (!result.status.ok()) return result;
  const int m = dwi.volume_count;
  const std::size_t n = dwi.grid.voxel_count();

  // Unknowns: Dxx Dxy Dxz Dyy Dyz Dzz ln(S0); ln S = -b g^T D g + ln S0.
  Eigen::MatrixXd x(m, 7);
  for (int v = 0; v < m; ++v) {
    const double b = dwi.bvals[v];
    // FSL tables may carry NaN for a b = 0 volume; b g g^T is zero there whatever g is.
    const Eigen::Vector3d g = (b == 0 && !dwi.bvecs[v].allFinite()) ? Eigen::Vector3d::Zero() : dwi.bvecs[v];
    if (!std::isfinite(b) || !g.allFinite()) {
      std::string msg = "gradient ";
      msg.append(std::to_string(v)).append(": b or direction is not finite");
      result.status = Status::error(StatusCode::invalid_input, std::move(msg));
      return result;
    }
    x.row(v) << -b * g.x() * g.x(), -2 * b * g.x() * g.y(), -2 * b * g.x() * g.z(), -b * g.y() * g.y(),
        -2 * b * g.y() * g.z(), -b * g.z() * g.z(), 1.0;
  }
  const double min_diffusivity = 1e-6 / std::max(1.0, (-x.leftCols<6>()).maxCoeff());
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> ols(x);
  if (ols.rank() < 7) {
    std::string m = "the gradient table does not determine a tensor (design matrix rank ";
    m.append(std::to_string(ols.rank())).append(" < 7)");
    result.status = Status::error(StatusCode::invalid_input, std::move(m));
    return result;
  }
  std::vector<int> b0;
  for (int v = 0; v < m; ++v)
    if (dwi.bvals[v] <= params.b0_threshold) b0.push_back(v);

  TensorVolume& out = result.volume;
  out.grid = dwi.grid;
  out.source = dwi.source;
  out.tensors.assign(n, Tensor6{});
  out.mask.assign(n, 0);
  std::vector<std::uint8_t> selected(n, 0), bad_signal(n, 0), clamped(n, 0);
  const Eigen::Matrix3d rot = dwi.grid.rotation();
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};

  parallel_chunks(n, 256, params.threads, [&](std::size_t begin, std::size_t end) {
    Eigen::VectorXd log_s(m), w(m);
    Eigen::MatrixXd xw(m, 7);
    for (std::size_t vox = begin; vox < end && !stop.load(std::memory_order_relaxed); ++vox) {
      const float* s = dwi.signal.data() + vox * std::size_t(m);
      bool finite = true, zero = false;
      double b0_sum = 0;
      for (int v = 0; v < m; ++v) finite = finite && std::isfinite(s[v]);
      for (int v = 0; v < m; ++v) zero = zero || !(s[v] > 0);
      for (int v : b0) b0_sum += s[v];
      if (params.mask.empty()) {
        // Default mask: b0 > 0 (no b0 volume: any signal > 0); NaN voxels count as selected so they are reported.
        bool any = false;
        for (int v = 0; v < m && b0.empty(); ++v) any = any || s[v] > 0;
        if (!(b0.empty() ? any : b0_sum > 0) && finite) continue;
      } else if (!params.mask[vox]) {
        continue;
      }
      selected[vox] = 1;
      if (!finite || !(b0.empty() || b0_sum > 0) || (zero && params.reject_zero_signal)) {
        bad_signal[vox] = 1;
        continue;
      }
      for (int v = 0; v < m; ++v) log_s[v] = std::log(std::max(double(s[v]), params.min_signal));
      const Eigen::VectorXd beta_ols = ols.solve(log_s);
      w = (x * beta_ols).array().exp();  // predicted signal; its square is the WLS weight
      xw = w.asDiagonal() * x;
      const Eigen::VectorXd beta = xw.colPivHouseholderQr().solve(w.cwiseProduct(log_s).eval());
      Eigen::Matrix3d d;
      d << beta[0], beta[1], beta[2], beta[1], beta[3], beta[4], beta[2], beta[4], beta[5];
      if (!d.allFinite()) continue;
      const Eigensystem e = eigensystem(d);
      if (!positive_definite(e.values, params.pd_tolerance)) {
        if (!params.clamp_eigenvalues) continue;
        const Eigen::Vector3d l = e.values.cwiseMax(min_diffusivity);
        d = e.vectors * l.asDiagonal() * e.vectors.transpose();
        clamped[vox] = 1;
      }
      out.tensors[vox] = Tensor6::from_matrix(rot * d * rot.transpose());
      out.mask[vox] = 1;
      if (((done.fetch_add(1) + 1) & 1023) == 0) {
        progress.report(double(done.load()) / double(n));
        if (progress.cancelled()) stop = true;
      }
    }
  });
  if (stop || progress.cancelled()) {
    result.status = Status::cancelled();
    return result;
  }
  for (std::size_t v = 0; v < n; ++v) {
    result.masked_in_voxels += selected[v];
    result.fitted_voxels += out.mask[v];
    result.rejected_signal += bad_signal[v];
    result.clamped_voxels += clamped[v];
  }
  result.rejected_voxels = result.masked_in_voxels - result.fitted_voxels;
  out.rejected_voxels = result.rejected_voxels;
  progress.report(1.0);
  return result;
}

}  // namespace tessera::dti
