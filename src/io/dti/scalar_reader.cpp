#include "tessera/io/dti/scalar_reader.hpp"

#include <teem/nrrd.h>

#include <climits>

#include "io/dti/dti_common.hpp"
#include "io/dti/nifti_file.hpp"
#include "io/dti/nrrd_file.hpp"

namespace tessera::io::dti {
namespace {

using namespace dti_detail;
using tessera::dti::ScalarVolume;

void set_dims(const std::filesystem::path& path, ScalarVolume& v, std::uint64_t x, std::uint64_t y, std::uint64_t z) {
  for (std::uint64_t d : {x, y, z})
    if (d > std::uint64_t(INT_MAX)) fail(path, "a grid dimension is over 2^31 - 1", StatusCode::unsupported);
  v.grid.dims = {int(x), int(y), int(z)};
}

}  // namespace

ScalarVolume read_scalar_volume(const std::filesystem::path& path) {
  const std::string suffix = format_suffix(path);
  ScalarVolume v;
  v.source = path.string();
  if (suffix == ".nii" || suffix == ".nii.gz") {
    NiftiFile f(path);
    const auto d = f.dims();
    for (int i = 4; i <= 7; ++i)
      if (d[i] != 1) fail(path, "expected a 3D scalar image (dimensions after the third must be 1)", StatusCode::unsupported);
    v.grid.voxel_to_world = f.voxel_to_world();
    set_dims(path, v, std::uint64_t(d[1]), std::uint64_t(d[2]), std::uint64_t(d[3]));
    f.load();
    v.values.resize(v.grid.voxel_count());
    for (std::size_t i = 0; i < v.values.size(); ++i) v.values[i] = float(f.value(i));
    return v;
  }
  if (suffix == ".nrrd" || suffix == ".nhdr") {
    NrrdFile f(path);
    const auto& axes = f.axes();
    if (axes.size() != 3 || f.space_axes().size() != 3)
      fail(path, "expected a 3D scalar NRRD with three space axes", StatusCode::unsupported);
    v.grid.voxel_to_world = f.voxel_to_world();
    set_dims(path, v, axes[0].size, axes[1].size, axes[2].size);
    f.load();
    v.values.resize(v.grid.voxel_count());
    for (std::size_t i = 0; i < v.values.size(); ++i) v.values[i] = float(f.value(i));
    return v;
  }
  fail(path, "not a scalar volume format (expected .nii, .nii.gz, .nrrd or .nhdr)", StatusCode::unsupported);
}

void write_scalar_volume(const std::filesystem::path& path, const ScalarVolume& v) {
  if (v.grid.voxel_count() == 0 || v.values.size() != v.grid.voxel_count())
    fail(path, "the volume's values do not match its grid", StatusCode::invalid_input);
  const std::string suffix = format_suffix(path);
  const auto& g = v.grid.dims;
  if (suffix == ".nii" || suffix == ".nii.gz") return write_nifti_float(path, {g[0], g[1], g[2]}, v.values, v.grid.voxel_to_world, 0);
  if (suffix == ".nrrd" || suffix == ".nhdr")
    return write_nrrd_float(path, {std::uint64_t(g[0]), std::uint64_t(g[1]), std::uint64_t(g[2])},
                            {nrrdKindSpace, nrrdKindSpace, nrrdKindSpace}, v.values, v.grid.voxel_to_world, false);
  fail(path, "not a scalar volume format (expected .nii, .nii.gz, .nrrd or .nhdr)", StatusCode::unsupported);
}

}  // namespace tessera::io::dti
