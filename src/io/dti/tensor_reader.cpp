#include "tessera/io/dti/tensor_reader.hpp"

#include <teem/nrrd.h>
#include <nifti2_io.h>

#include <Eigen/Dense>
#include <climits>

#include "io/dti/dti_common.hpp"
#include "io/dti/nifti_file.hpp"
#include "io/dti/nrrd_file.hpp"

namespace tessera::io::dti {
namespace {

using namespace dti_detail;
using tessera::dti::Tensor6;
using tessera::dti::TensorVolume;

void set_dims(const std::filesystem::path& path, TensorVolume& v, std::uint64_t x, std::uint64_t y, std::uint64_t z) {
  for (std::uint64_t d : {x, y, z})
    if (d > std::uint64_t(INT_MAX)) fail(path, "a grid dimension is over 2^31 - 1", StatusCode::unsupported);
  v.grid.dims = {int(x), int(y), int(z)};
}

TensorVolume read_nrrd_tensors(const std::filesystem::path& path) {
  NrrdFile f(path);
  const auto& axes = f.axes();
  if (axes.size() != 4)
    fail(path, "expected 4 axes (6 or 7 tensor values and three space axes)", StatusCode::unsupported);
  auto is_tensor_kind = [](int k) { return k == nrrdKind3DSymMatrix || k == nrrdKind3DMaskedSymMatrix; };
  int taxis = -1;
  if (is_tensor_kind(axes[0].kind)) taxis = 0;
  else if (is_tensor_kind(axes[3].kind)) taxis = 3;
  else if (is_tensor_kind(axes[1].kind) || is_tensor_kind(axes[2].kind))
    fail(path, "the tensor axis must be the first or the last axis (found it between the space axes)", StatusCode::unsupported);
  else
    fail(path, "no axis of kind 3D-symmetric-matrix or 3D-masked-symmetric-matrix on the first or last axis",
         StatusCode::unsupported);
  const bool masked = axes[taxis].kind == nrrdKind3DMaskedSymMatrix;
  const std::uint64_t ncomp = masked ? 7 : 6;
  if (axes[taxis].size != ncomp)
    fail(path, masked ? "a 3D-masked-symmetric-matrix axis must have 7 values" : "a 3D-symmetric-matrix axis must have 6 values",
         StatusCode::parse_error);
  if (axes[taxis].has_direction) fail(path, "the tensor axis has a space direction (expected \"none\")", StatusCode::parse_error);
  const std::vector<int> s = f.space_axes();
  if (s.size() != 3) fail(path, "expected three space axes with space directions", StatusCode::unsupported);
  TensorVolume v;
  v.source = path.string();
  v.grid.voxel_to_world = f.voxel_to_world();
  set_dims(path, v, axes[s[0]].size, axes[s[1]].size, axes[s[2]].size);
  const Eigen::Matrix3d to_world = f.measurement_to_world();
  f.load();
  const std::size_t n = v.grid.voxel_count();
  v.tensors.resize(n);
  v.mask.assign(n, 1);
  for (std::size_t vox = 0; vox < n; ++vox) {
    auto at = [&](std::uint64_t c) { return f.value(taxis == 0 ? c + ncomp * vox : vox + n * c); };
    std::uint64_t c = 0;
    if (masked) v.mask[vox] = at(c++) >= 0.5 ? 1 : 0;  // teem's convention: confidence above 0.5
    Tensor6 t{float(at(c)), float(at(c + 1)), float(at(c + 2)), float(at(c + 3)), float(at(c + 4)), float(at(c + 5))};
    v.tensors[vox] = t.finite() ? rotate(t, to_world) : t;
  }
  v.rejected_voxels = reject_bad_tensors(v.tensors, v.mask);
  return v;
}

TensorVolume read_nifti_tensors(const std::filesystem::path& path) {
  NiftiFile f(path);
  const auto d = f.dims();
  if (d[0] != 5 || d[4] != 1 || d[5] != 6)
    fail(path, "expected a 5D NIfTI tensor image X x Y x Z x 1 x 6 (dim[4] = 1, dim[5] = 6)", StatusCode::unsupported);
  if (f.intent_code() != NIFTI_INTENT_SYMMATRIX && f.intent_code() != NIFTI_INTENT_NONE)
    fail(path, "intent code is neither SYMMATRIX (1005) nor none", StatusCode::unsupported);
  TensorVolume v;
  v.source = path.string();
  v.grid.voxel_to_world = f.voxel_to_world();
  set_dims(path, v, std::uint64_t(d[1]), std::uint64_t(d[2]), std::uint64_t(d[3]));
  const Eigen::Matrix3d r = v.grid.rotation();
  f.load();
  const std::size_t n = v.grid.voxel_count();
  v.tensors.resize(n);
  v.mask.assign(n, 1);
  for (std::size_t vox = 0; vox < n; ++vox) {
    auto at = [&](std::size_t c) { return float(f.value(vox + n * c)); };
    // Lower triangle row by row: Dxx, Dxy, Dyy, Dxz, Dyz, Dzz (nifti1.h, dipy).
    Tensor6 t{at(0), at(1), at(3), at(2), at(4), at(5)};
    v.tensors[vox] = t.finite() ? rotate(t, r) : t;
  }
  v.rejected_voxels = reject_bad_tensors(v.tensors, v.mask);
  return v;
}

void check_volume(const std::filesystem::path& path, const TensorVolume& v) {
  const std::size_t n = v.grid.voxel_count();
  if (n == 0 || v.tensors.size() != n || v.mask.size() != n)
    fail(path, "the volume's tensors or mask do not match its grid", StatusCode::invalid_input);
}

}  // namespace

TensorVolume read_tensor_volume(const std::filesystem::path& path) {
  const std::string suffix = format_suffix(path);
  if (suffix == ".nrrd" || suffix == ".nhdr") return read_nrrd_tensors(path);
  if (suffix == ".nii" || suffix == ".nii.gz") return read_nifti_tensors(path);
  fail(path, "not a tensor volume format (expected .nrrd, .nhdr, .nii or .nii.gz)", StatusCode::unsupported);
}

void write_tensor_nrrd(const std::filesystem::path& path, const TensorVolume& v) {
  check_volume(path, v);
  const std::size_t n = v.grid.voxel_count();
  std::vector<float> data(7 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Tensor6& t = v.tensors[i];
    const float vals[7] = {v.mask[i] ? 1.0f : 0.0f, t.xx, t.xy, t.xz, t.yy, t.yz, t.zz};
    std::copy(vals, vals + 7, data.begin() + std::ptrdiff_t(7 * i));
  }
  const auto& g = v.grid.dims;
  write_nrrd_float(path, {7, std::uint64_t(g[0]), std::uint64_t(g[1]), std::uint64_t(g[2])},
                   {nrrdKind3DMaskedSymMatrix, nrrdKindSpace, nrrdKindSpace, nrrdKindSpace}, data, v.grid.voxel_to_world, true);
}

void write_tensor_nifti(const std::filesystem::path& path, const TensorVolume& v) {
  check_volume(path, v);
  check_affine(path, v.grid.voxel_to_world);
  const std::size_t n = v.grid.voxel_count();
  // Back into the voxel frame: the inverse of the reader's R D R^T (R orthonormal for the usual
  // affines; the inverse keeps a sheared one exact too).
  const Eigen::Matrix3d rinv = v.grid.rotation().inverse();
  std::vector<float> data(6 * n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    if (!v.mask[i]) continue;
    const Tensor6 t = rotate(v.tensors[i], rinv);
    const float vals[6] = {t.xx, t.xy, t.yy, t.xz, t.yz, t.zz};
    for (std::size_t c = 0; c < 6; ++c) data[i + n * c] = vals[c];
  }
  const auto& g = v.grid.dims;
  write_nifti_float(path, {g[0], g[1], g[2], 1, 6}, data, v.grid.voxel_to_world, NIFTI_INTENT_SYMMATRIX);
}

void write_tensor_volume(const std::filesystem::path& path, const TensorVolume& v) {
  const std::string suffix = format_suffix(path);
  if (suffix == ".nrrd" || suffix == ".nhdr") return write_tensor_nrrd(path, v);
  if (suffix == ".nii" || suffix == ".nii.gz") return write_tensor_nifti(path, v);
  fail(path, "not a tensor volume format (expected .nrrd, .nhdr, .nii or .nii.gz)", StatusCode::unsupported);
}

}  // namespace tessera::io::dti
