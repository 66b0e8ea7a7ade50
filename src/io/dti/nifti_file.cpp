#include "io/dti/nifti_file.hpp"

#include <nifti2_io.h>

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <cstring>
#include <mutex>

#include "io/dti/dti_common.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io::dti_detail {
namespace {

nifti_image* img(void* p) { return static_cast<nifti_image*>(p); }

// nifticlib prints its diagnostics to stderr at debug level >= 1; the reader reports its own.
void quiet_nifticlib() {
  static std::once_flag once;
  std::call_once(once, [] { nifti_set_debug_level(0); });
}

// nifticlib keeps its options (debug level, extension handling) in process globals; calls into it
// are serialised like teem's.
std::mutex& nifti_mutex() {
  static std::mutex m;
  return m;
}

bool supported_type(int dt) {
  switch (dt) {
    case DT_UINT8: case DT_INT8: case DT_INT16: case DT_UINT16: case DT_INT32: case DT_UINT32:
    case DT_FLOAT32: case DT_FLOAT64:
      return true;
    default:
      return false;
  }
}

bool gzipped(const std::filesystem::path& p) { return format_suffix(p) == ".nii.gz"; }

template <class T>
T load(const unsigned char* p, bool swap) {
  T v;
  std::memcpy(&v, p, sizeof v);
  if (swap) {
    unsigned char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    std::reverse(b, b + sizeof v);
    std::memcpy(&v, b, sizeof v);
  }
  return v;
}

// nifticlib prints some refusals to stderr whatever the debug level ("** ERROR:
// nifti_convert_n1hdr2nim: bad dim[0]") and leaks the half-made image on that path (found by
// fuzz_dti_nifti). So the raw header's fields that it judges are checked here first, and only
// a header that passes reaches nifticlib.
void check_raw_header(const std::filesystem::path& path) {
  unsigned char h[544] = {};
  std::size_t got = 0;
  if (gzipped(path)) {
    gzFile gz = gzopen(path.c_str(), "rb");
    if (!gz) fail(path, "cannot open", StatusCode::io_error);
    const int n = gzread(gz, h, sizeof h);
    gzclose(gz);
    if (n < 0) fail(path, "not a readable gzip stream", StatusCode::parse_error);
    got = std::size_t(n);
  } else {
    std::ifstream in(path, std::ios::binary);
    in.read(reinterpret_cast<char*>(h), sizeof h);
    got = std::size_t(in.gcount());
  }
  if (got < 348) fail(path, "too short for a NIfTI header (348 bytes)", StatusCode::parse_error);
  const std::int32_t size = load<std::int32_t>(h, false);
  const bool swap = size != 348 && size != 540;
  const std::int32_t hsize = load<std::int32_t>(h, swap);
  if (hsize != 348 && hsize != 540) fail(path, "not a NIfTI file (sizeof_hdr is neither 348 nor 540)", StatusCode::parse_error);
  std::int64_t dim[8];
  int datatype = 0;
  double vox_offset = 0;
  if (hsize == 348) {
    if (std::memcmp(h + 344, "n+1", 4) != 0)
      fail(path, "not a single-file NIfTI-1 image (magic is not \"n+1\")", StatusCode::parse_error);
    for (int i = 0; i < 8; ++i) dim[i] = load<std::int16_t>(h + 40 + 2 * i, swap);
    datatype = load<std::int16_t>(h + 70, swap);
    vox_offset = load<float>(h + 108, swap);
  } else {
    if (got < 540) fail(path, "too short for a NIfTI-2 header (540 bytes)", StatusCode::parse_error);
    if (std::memcmp(h + 4, "n+2", 4) != 0)
      fail(path, "not a single-file NIfTI-2 image (magic is not \"n+2\")", StatusCode::parse_error);
    datatype = load<std::int16_t>(h + 12, swap);
    for (int i = 0; i < 8; ++i) dim[i] = load<std::int64_t>(h + 16 + 8 * i, swap);
    vox_offset = double(load<std::int64_t>(h + 168, swap));
  }
  if (dim[0] < 1 || dim[0] > 7) fail(path, "header dim[0] is not between 1 and 7", StatusCode::parse_error);
  for (int i = 1; i <= dim[0]; ++i)
    if (dim[i] < 1) fail(path, "header has a dimension below 1", StatusCode::parse_error);
  if (!supported_type(datatype))
    fail(path, "data type is not one of uint8, int8, int16, uint16, int32, uint32, float32, float64",
         StatusCode::unsupported);
  if (!std::isfinite(vox_offset) || vox_offset < 0 || vox_offset > double(max_volume_bytes))
    fail(path, "vox_offset is negative, not finite or absurd", StatusCode::parse_error);
}

}  // namespace

NiftiFile::NiftiFile(const std::filesystem::path& path) : path_(path) {
  quiet_nifticlib();
  const std::uint64_t file_size = check_input_file(path);
  const std::string suffix = format_suffix(path);
  if (suffix != ".nii" && suffix != ".nii.gz")
    fail(path, "expected a single-file NIfTI image (.nii or .nii.gz)", StatusCode::unsupported);
  if (!gzipped(path) && file_size < 348) fail(path, "too short for a NIfTI header (348 bytes)", StatusCode::parse_error);
  check_raw_header(path);
  std::unique_lock<std::mutex> lock(nifti_mutex());
  nifti_image* nim = nifti_image_read(path.c_str(), 0);
  lock.unlock();
  if (!nim) fail(path, "not a readable NIfTI-1/NIfTI-2 header (nifticlib refused it)", StatusCode::parse_error);
  image_.reset(nim);
  const std::int64_t ndim = nim->dim[0];
  if (ndim < 1 || ndim > 7) fail(path, "header dim[0] is not between 1 and 7", StatusCode::parse_error);
  std::vector<std::uint64_t> factors;
  for (int d = 1; d <= 7; ++d) {
    if (d <= ndim && nim->dim[d] < 1) fail(path, "header has a dimension below 1", StatusCode::parse_error);
    if (d <= ndim) factors.push_back(std::uint64_t(nim->dim[d]));
  }
  if (!supported_type(nim->datatype))
    fail(path, "data type is not one of uint8, int8, int16, uint16, int32, uint32, float32, float64",
         StatusCode::unsupported);
  factors.push_back(std::uint64_t(nim->nbyper));
  const std::uint64_t bytes = checked_bytes(path, factors, "the image data");
  if (!gzipped(path)) {
    if (nim->iname_offset < 0 || std::uint64_t(nim->iname_offset) + bytes > file_size) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "truncated: the header describes %llu data bytes from offset %lld, the file has %llu bytes",
                    (unsigned long long)bytes, (long long)nim->iname_offset, (unsigned long long)file_size);
      fail(path, buf, StatusCode::parse_error);
    }
  } else if (bytes / 1032 > file_size) {
    // deflate expands at most ~1032:1, so such a header cannot describe this file's data.
    fail(path, "the header describes more data than this compressed file can hold", StatusCode::parse_error);
  }
  if (nim->scl_slope != 0 && std::isfinite(nim->scl_slope)) {
    slope_ = nim->scl_slope;
    inter_ = std::isfinite(nim->scl_inter) ? nim->scl_inter : 0.0;
  }
}

NiftiFile::~NiftiFile() = default;

void NiftiFile::release(void* image) { nifti_image_free(img(image)); }

std::array<std::int64_t, 8> NiftiFile::dims() const {
  std::array<std::int64_t, 8> d{};
  for (int i = 0; i < 8; ++i) d[i] = (i == 0 || i <= img(image_.get())->dim[0]) ? img(image_.get())->dim[i] : 1;
  return d;
}

int NiftiFile::intent_code() const { return img(image_.get())->intent_code; }
int NiftiFile::datatype() const { return img(image_.get())->datatype; }
std::uint64_t NiftiFile::element_count() const { return std::uint64_t(img(image_.get())->nvox); }

Eigen::Matrix4d NiftiFile::voxel_to_world() const {
  const nifti_image* nim = img(image_.get());
  Eigen::Matrix4d a = Eigen::Matrix4d::Identity();
  const nifti_dmat44* m = nim->sform_code > 0 ? &nim->sto_xyz : nim->qform_code > 0 ? &nim->qto_xyz : nullptr;
  if (m) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) a(r, c) = m->m[r][c];
  } else {
    a(0, 0) = nim->dx > 0 ? nim->dx : 1.0;
    a(1, 1) = nim->dy > 0 ? nim->dy : 1.0;
    a(2, 2) = nim->dz > 0 ? nim->dz : 1.0;
  }
  a.row(3) << 0, 0, 0, 1;
  check_affine(path_, a);
  return a;
}

void NiftiFile::load() {
  std::lock_guard<std::mutex> lock(nifti_mutex());
  if (nifti_image_load(img(image_.get())) != 0 || !img(image_.get())->data)
    fail(path_, "cannot read the image data (truncated or corrupt)", StatusCode::parse_error);
}

double NiftiFile::value(std::size_t i) const {
  const void* d = img(image_.get())->data;
  double v = 0;
  switch (img(image_.get())->datatype) {
    case DT_UINT8: v = static_cast<const std::uint8_t*>(d)[i]; break;
    case DT_INT8: v = static_cast<const std::int8_t*>(d)[i]; break;
    case DT_INT16: v = static_cast<const std::int16_t*>(d)[i]; break;
    case DT_UINT16: v = static_cast<const std::uint16_t*>(d)[i]; break;
    case DT_INT32: v = static_cast<const std::int32_t*>(d)[i]; break;
    case DT_UINT32: v = static_cast<const std::uint32_t*>(d)[i]; break;
    case DT_FLOAT32: v = static_cast<const float*>(d)[i]; break;
    case DT_FLOAT64: v = static_cast<const double*>(d)[i]; break;
    default: break;
  }
  return v * slope_ + inter_;
}

bool looks_like_nifti(const std::filesystem::path& path, std::array<std::int64_t, 8>* dims) {
  try {
    NiftiFile f(path);
    if (dims) *dims = f.dims();
    return true;
  } catch (...) {
    return false;
  }
}

void write_nifti_float(const std::filesystem::path& path, const std::vector<std::int64_t>& dims,
                       const std::vector<float>& data, const Eigen::Matrix4d& affine, int intent_code) {
  quiet_nifticlib();
  const std::string suffix = format_suffix(path);
  if (suffix != ".nii" && suffix != ".nii.gz") fail(path, "NIfTI output must end in .nii or .nii.gz", StatusCode::unsupported);
  check_affine(path, affine);
  int64_t d[8] = {std::int64_t(dims.size()), 1, 1, 1, 1, 1, 1, 1};
  std::uint64_t n = 1;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    d[i + 1] = dims[i];
    n *= std::uint64_t(dims[i]);
  }
  if (n != data.size()) fail(path, "internal: data size does not match the dimensions", StatusCode::internal);
  StagedOutput stage(path);
  const std::filesystem::path staged = stage.staged(path.filename().string());
  nifti_image* nim = nifti_make_new_nim(d, DT_FLOAT32, 0);
  if (!nim) fail(path, "nifticlib could not create the image", StatusCode::internal);
  struct Free { nifti_image* p; ~Free() { p->data = nullptr; nifti_image_free(p); } } guard{nim};
  nim->data = const_cast<float*>(data.data());  // only read by nifti_image_write; detached by Free
  nim->nifti_type = NIFTI_FTYPE_NIFTI1_1;
  nim->intent_code = intent_code;
  if (intent_code == NIFTI_INTENT_SYMMATRIX) std::snprintf(nim->intent_name, sizeof nim->intent_name, "DTI");
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) nim->sto_xyz.m[r][c] = affine(r, c);
  nim->sform_code = NIFTI_XFORM_SCANNER_ANAT;
  nim->qform_code = NIFTI_XFORM_SCANNER_ANAT;
  nifti_dmat44_to_quatern(nim->sto_xyz, &nim->quatern_b, &nim->quatern_c, &nim->quatern_d, &nim->qoffset_x,
                          &nim->qoffset_y, &nim->qoffset_z, &nim->dx, &nim->dy, &nim->dz, &nim->qfac);
  nim->pixdim[0] = nim->qfac;
  nim->pixdim[1] = nim->dx;
  nim->pixdim[2] = nim->dy;
  nim->pixdim[3] = nim->dz;
  nim->xyz_units = NIFTI_UNITS_MM;
  nim->scl_slope = 1;
  nim->scl_inter = 0;
  if (nifti_set_filenames(nim, staged.c_str(), 0, 1) != 0) fail(path, "nifticlib refused the file name", StatusCode::io_error);
  {
    std::lock_guard<std::mutex> lock(nifti_mutex());
    nifti_image_write(nim);
  }
  std::error_code ec;
  if (!std::filesystem::exists(staged, ec) || std::filesystem::file_size(staged, ec) < 348)
    fail(path, "nifticlib could not write the file", StatusCode::io_error);
  stage.commit();
}

}  // namespace tessera::io::dti_detail
