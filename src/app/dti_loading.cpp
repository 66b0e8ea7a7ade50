#include "tessera/app/dti_loading.hpp"

#include <cctype>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "tessera/core/status.hpp"
#include "tessera/io/dti/dti_formats.hpp"
#include "tessera/io/dti/dwi_reader.hpp"
#include "tessera/io/dti/scalar_reader.hpp"
#include "tessera/io/dti/tensor_reader.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

namespace {
std::string dims_text(const dti::VolumeGrid& g) {
  return std::to_string(g.dims[0]) + "x" + std::to_string(g.dims[1]) + "x" + std::to_string(g.dims[2]);
}
}  // namespace

fs::path dwi_sibling(const fs::path& nifti, const char* extension) {
  std::string stem = nifti.string();
  for (const std::string s : {".nii.gz", ".nii"})
    if (stem.size() > s.size() && stem.compare(stem.size() - s.size(), s.size(), s) == 0) {
      stem.resize(stem.size() - s.size());
      stem += extension;
      return fs::exists(stem) ? fs::path(stem) : fs::path();
    }
  return {};
}

bool is_tensor_or_dwi_file(const fs::path& path) {
  // By name, not by sniffing: a damaged volume then reaches the reader, which says what is wrong.
  std::string name = path.filename().string();
  for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
  for (const std::string ext : {".nhdr", ".nrrd", ".nii", ".nii.gz"})
    if (name.size() > ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0) return true;
  return false;
}

LoadedTensors load_tensors(const fs::path& file, fs::path bval, fs::path bvec, const fs::path& mask) {
  LoadedTensors out;
  if (io::dti::is_tensor_file(file)) {
    out.volume = io::dti::read_tensor_volume(file);
    return out;
  }
  std::error_code ec;
  if (!fs::exists(file, ec)) throw Error(StatusCode::io_error, file.string() + ": no such file");
  if (fs::is_directory(file, ec)) throw Error(StatusCode::invalid_input, file.string() + ": a directory, not a tensor volume or DWI");
  if (bval.empty()) bval = dwi_sibling(file, ".bval");
  if (bvec.empty()) bvec = dwi_sibling(file, ".bvec");
  if (bval.empty() || bvec.empty()) {
    // No gradient table: it was meant as tensors, and the reader says what is wrong with it
    // (truncated, a bad header field, too large) better than a sniffer's "no".
    out.volume = io::dti::read_tensor_volume(file);
    return out;
  }
  const dti::DwiVolume dwi = io::dti::read_dwi(file, bval, bvec);
  dti::TensorFitParams fp;
  if (!mask.empty()) {
    const dti::ScalarVolume m = io::dti::read_scalar_volume(mask);
    if (m.grid.dims != dwi.grid.dims)
      throw Error(StatusCode::invalid_input, mask.string() + ": mask of " + dims_text(m.grid) + " voxels for a DWI of " + dims_text(dwi.grid));
    fp.mask = dti::mask_from_scalar(m);
  }
  out.fit = dti::fit_tensors(dwi, fp);
  if (!out.fit.status.ok()) throw Error(out.fit.status.code, file.string() + ": " + out.fit.status.message);
  out.volume = std::move(out.fit.volume);
  out.volume.source = file.string();
  out.fitted = true;
  return out;
}

dti::SeedSpec parse_seed_spec(const std::string& spec, dti::ScalarVolume& mask_storage) {
  std::istringstream in(spec);
  std::string kind;
  in >> kind;
  dti::SeedSpec s;
  auto numbers = [&](std::size_t n, const char* form) {
    std::vector<double> v(n);
    for (double& x : v)
      if (!(in >> x) || !std::isfinite(x)) throw Error(StatusCode::invalid_input, "--seeds \"" + spec + "\": expected " + form);
    std::string rest;
    if (in >> rest) throw Error(StatusCode::invalid_input, "--seeds \"" + spec + "\": expected " + form + ", then nothing");
    return v;
  };
  if (kind == "sphere") {
    const auto v = numbers(4, "sphere X Y Z R (mm)");
    if (!(v[3] > 0)) throw Error(StatusCode::invalid_input, "--seeds \"" + spec + "\": the radius must be positive");
    s.kind = dti::SeedSpec::Kind::sphere;
    s.centre = {v[0], v[1], v[2]};
    s.radius_mm = v[3];
  } else if (kind == "box") {
    const auto v = numbers(6, "box X0 Y0 Z0 X1 Y1 Z1 (mm)");
    s.kind = dti::SeedSpec::Kind::box;
    s.corner_a = {v[0], v[1], v[2]};
    s.corner_b = {v[3], v[4], v[5]};
  } else if (kind == "fa") {
    const auto v = numbers(1, "fa T (0..1)");
    if (!(v[0] >= 0 && v[0] <= 1)) throw Error(StatusCode::invalid_input, "--seeds \"" + spec + "\": FA threshold outside 0..1");
    s.kind = dti::SeedSpec::Kind::fa_threshold;
    s.fa_threshold = v[0];
  } else if (kind == "mask") {
    std::string file;
    std::getline(in >> std::ws, file);
    if (file.empty()) throw Error(StatusCode::invalid_input, "--seeds \"" + spec + "\": expected mask FILE");
    mask_storage = io::dti::read_scalar_volume(file);
    s.kind = dti::SeedSpec::Kind::mask;
    s.mask_volume = &mask_storage;
  } else {
    throw Error(StatusCode::invalid_input, "--seeds \"" + spec + "\": expected sphere X Y Z R, box X0 Y0 Z0 X1 Y1 Z1, mask FILE or fa T");
  }
  return s;
}

}  // namespace tessera::app
