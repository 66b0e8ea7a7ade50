#include "tessera/io/dti/dwi_reader.hpp"

#include <Eigen/Dense>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <string>

#include "io/dti/dti_common.hpp"
#include "io/dti/nifti_file.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io::dti {
namespace {

using namespace dti_detail;

struct Row {
  int line = 0;
  std::vector<double> values;
};

// Whitespace-separated numbers, one row per non-empty line; "nan" is a number here (dipy).
std::vector<Row> read_rows(const std::filesystem::path& path) {
  const std::string text = read_input_file(path, std::uint64_t(64) << 20);
  std::vector<Row> rows;
  int line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++line;
    std::string s = text.substr(pos, end - pos);
    pos = end + 1;
    Row row{line, {}};
    const char* p = s.c_str();
    while (true) {
      while (*p == ' ' || *p == '\t' || *p == '\r' || *p == ',') ++p;
      if (!*p) break;
      char* q = nullptr;
      errno = 0;
      const double v = std::strtod(p, &q);
      if (q == p || errno == ERANGE || (*q && *q != ' ' && *q != '\t' && *q != '\r' && *q != ',')) {
        std::string what = "expected a number, found \"";
        what.append(shorten_for_message(std::string(p, std::min<std::size_t>(std::strlen(p), 20))));
        what.append("\"");
        throw ParseError({path.string(), line, int(p - s.c_str()) + 1}, what);
      }
      row.values.push_back(v);
      p = q;
    }
    if (!row.values.empty()) rows.push_back(std::move(row));
  }
  return rows;
}

std::string count_message(const char* what, std::size_t got, std::size_t want) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s has %zu values, the image has %zu volumes", what, got, want);
  return buf;
}

}  // namespace

tessera::dti::DwiVolume read_dwi(const std::filesystem::path& nifti, const std::filesystem::path& bval,
                                 const std::filesystem::path& bvec) {
  NiftiFile f(nifti);
  const auto d = f.dims();
  if (d[0] != 4 || d[4] < 1) fail(nifti, "expected a 4D NIfTI (X x Y x Z x volumes)", StatusCode::unsupported);
  const std::size_t nvol = std::size_t(d[4]);
  if (d[4] > INT_MAX) fail(nifti, "more than 2^31 - 1 volumes", StatusCode::unsupported);
  for (int i = 1; i <= 3; ++i)
    if (d[i] > INT_MAX) fail(nifti, "a grid dimension is over 2^31 - 1", StatusCode::unsupported);
  // Gradient tables first: they are small, and a mismatch should not cost reading the image.
  const std::vector<Row> brows = read_rows(bval);
  if (brows.size() != 1) {
    if (brows.empty()) throw ParseError({bval.string(), 1, 0}, "expected one row of b-values, the file has none");
    throw ParseError({bval.string(), brows[1].line, 1}, "expected one row of b-values, found a second row");
  }
  const std::vector<double>& b = brows[0].values;
  if (b.size() != nvol) throw ParseError({bval.string(), brows[0].line, 0}, count_message("the row", b.size(), nvol));
  for (std::size_t v = 0; v < nvol; ++v)
    if (!std::isfinite(b[v]) || b[v] < 0) {
      char buf[80];
      std::snprintf(buf, sizeof buf, "b-value %zu is negative or not finite", v + 1);
      throw ParseError({bval.string(), brows[0].line, 0}, buf);
    }
  const std::vector<Row> vrows = read_rows(bvec);
  std::vector<Eigen::Vector3d> g(nvol);
  std::vector<int> gline(nvol);
  bool fsl = vrows.size() == 3;
  if (fsl) {
    for (const Row& r : vrows)
      if (r.values.size() != nvol) throw ParseError({bvec.string(), r.line, 0}, count_message("the row", r.values.size(), nvol));
    for (std::size_t v = 0; v < nvol; ++v) {
      g[v] = Eigen::Vector3d(vrows[0].values[v], vrows[1].values[v], vrows[2].values[v]);
      gline[v] = vrows[0].line;
    }
  } else {
    if (vrows.size() != nvol) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "expected 3 rows of %zu values (FSL) or %zu rows of 3, found %zu rows", nvol, nvol,
                    vrows.size());
      throw ParseError({bvec.string(), vrows.empty() ? 1 : vrows.back().line, 0}, buf);
    }
    for (std::size_t v = 0; v < nvol; ++v) {
      if (vrows[v].values.size() != 3) throw ParseError({bvec.string(), vrows[v].line, 0}, "expected 3 values (x y z) on this row");
      g[v] = Eigen::Vector3d(vrows[v].values[0], vrows[v].values[1], vrows[v].values[2]);
      gline[v] = vrows[v].line;
    }
  }
  tessera::dti::DwiVolume dwi;
  dwi.bvals = b;
  dwi.bvecs.resize(nvol);
  for (std::size_t v = 0; v < nvol; ++v) {
    const double norm = g[v].allFinite() ? g[v].norm() : std::numeric_limits<double>::quiet_NaN();
    if (b[v] == 0 && !(norm > 0)) {
      dwi.bvecs[v].setZero();  // b0: dipy writes nan nan nan, FSL 0 0 0
    } else if (!(norm > 1e-6)) {
      char buf[120];
      std::snprintf(buf, sizeof buf, "gradient %zu is zero or not a number but its b-value is %g", v + 1, b[v]);
      throw ParseError({bvec.string(), gline[v], 0}, buf);
    } else {
      dwi.bvecs[v] = g[v] / norm;
    }
  }
  dwi.source = nifti.string();
  dwi.volume_count = int(nvol);
  dwi.grid.voxel_to_world = f.voxel_to_world();
  dwi.grid.dims = {int(d[1]), int(d[2]), int(d[3])};
  f.load();
  const std::size_t n = dwi.grid.voxel_count();
  dwi.signal.resize(n * nvol);
  for (std::size_t v = 0; v < nvol; ++v)
    for (std::size_t vox = 0; vox < n; ++vox) dwi.signal[vox * nvol + v] = float(f.value(vox + n * v));
  return dwi;
}

}  // namespace tessera::io::dti
