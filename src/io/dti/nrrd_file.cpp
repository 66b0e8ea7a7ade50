#include "io/dti/nrrd_file.hpp"

#include <teem/nrrd.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <mutex>

#include "io/dti/dti_common.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io::dti_detail {
namespace {

Nrrd* nr(void* p) { return static_cast<Nrrd*>(p); }

// teem keeps its messages in biff, outermost call first: "[nrrd] nrrdLoad: trouble reading
// FILE", ..., "[nrrd] _nrrdFieldCheck_kinds: axis 0 kind ... requires size 7, but have 6". The
// reader keeps the lines that say something (the innermost few), without teem's function names.
std::string teem_message() {
  char* err = biffGetDone(NRRD);
  const std::string all = err ? err : "";
  std::free(err);
  std::vector<std::string> useful;
  std::size_t pos = 0;
  while (pos < all.size()) {
    std::size_t end = all.find('\n', pos);
    if (end == std::string::npos) end = all.size();
    std::string line = all.substr(pos, end - pos);
    pos = end + 1;
    if (line.rfind("[nrrd] ", 0) == 0) line.erase(0, 7);
    const std::size_t colon = line.find(": ");
    if (colon != std::string::npos && line.find(' ') > colon) line.erase(0, colon + 2);  // "function: "
    else if (!line.empty() && line.back() == ':' && line.find(' ') == std::string::npos) continue;  // "function:" alone
    if (line.empty() || line == "trouble" || line.rfind("trouble reading", 0) == 0 || line.rfind("problem with nrrd", 0) == 0 ||
        line.rfind("trouble with ", 0) == 0)
      continue;
    useful.push_back(line);
  }
  if (useful.empty()) return "teem gave no reason";
  std::string s;
  for (std::size_t i = useful.size() > 3 ? useful.size() - 3 : 0; i < useful.size(); ++i) {
    if (!s.empty()) s.append("; ");
    s.append(useful[i]);
  }
  return shorten_for_message(s, 300);
}

// teem keeps its error messages (biff) and verbosity in process globals: calls into it are
// serialised so two volumes loading in background jobs cannot mix their messages.
std::mutex& teem_mutex() {
  static std::mutex m;
  return m;
}

void quiet_teem() {
  static std::once_flag once;
  std::call_once(once, [] { nrrdStateVerboseIO = 0; });
}

struct IoState {
  NrrdIoState* nio = nrrdIoStateNew();
  ~IoState() { nrrdIoStateNix(nio); }
};

// teem opens the (first) detached data file even when asked for the header alone, so a header
// naming a FIFO or a device would block inside teem. The data file names are checked here first,
// through the input policy (regular files only), from the header text itself.
void check_data_files(const std::filesystem::path& path) {
  constexpr std::size_t kMaxHeader = 1u << 20;
  std::ifstream in(path, std::ios::binary);
  std::string text(kMaxHeader, '\0');
  in.read(text.data(), std::streamsize(text.size()));
  text.resize(std::size_t(in.gcount()));
  // teem falls back to its other formats (plain-text matrices, PNM, PNG, VTK) when the magic is
  // missing, which would read a stray file as numbers; its text reader also leaks on a bad line
  // (fuzz_dti_nrrd). Only real NRRD headers go on.
  if (text.size() < 8 || text.compare(0, 7, "NRRD000") != 0 || text[7] < '1' || text[7] > '9')
    fail(path, "not a NRRD file (expected the magic NRRD0001 ... NRRD0005 at byte 0)", StatusCode::parse_error);
  std::vector<std::string> lines;
  std::size_t pos = 0;
  bool ended = false;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) { ended = true; break; }  // attached data follows
    lines.push_back(line);
  }
  if (!ended && text.size() == kMaxHeader) fail(path, "no end of the NRRD header within its first 1 MiB", StatusCode::parse_error);
  const std::filesystem::path dir = path.parent_path();
  auto check = [&](std::string name) {
    while (!name.empty() && name.front() == ' ') name.erase(0, 1);
    while (!name.empty() && name.back() == ' ') name.pop_back();
    if (name.empty()) fail(path, "\"data file:\" names no file", StatusCode::parse_error);
    std::filesystem::path p(name);
    if (p.is_relative()) p = dir / p;
    try {
      check_input_file(p);
    } catch (const Error& e) {  // "P: no such file" / "P: is a FIFO (named pipe) ..."
      std::string msg = "data file ";
      msg.append(e.what());
      fail(path, msg, e.code());
    }
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    std::size_t colon;
    if (l.rfind("data file:", 0) == 0) colon = 10;
    else if (l.rfind("datafile:", 0) == 0) colon = 9;
    else continue;
    std::string value = l.substr(colon);
    while (!value.empty() && value.front() == ' ') value.erase(0, 1);
    if (value.rfind("LIST", 0) == 0) {
      for (std::size_t j = i + 1; j < lines.size(); ++j) check(lines[j]);
      // LIST runs to the end of the header, so no other field can follow it.
      return;
    }
    if (value.find('%') != std::string::npos)
      fail(path, "numbered detached data files (\"data file: FORMAT min max step\") are not supported", StatusCode::unsupported);
    check(value);
  }
}

const Eigen::Matrix3d lps_to_ras = Eigen::Vector3d(-1, -1, 1).asDiagonal();

}  // namespace

NrrdFile::NrrdFile(const std::filesystem::path& path) : path_(path) {
  quiet_teem();
  check_input_file(path);
  const std::string suffix = format_suffix(path);
  if (suffix != ".nrrd" && suffix != ".nhdr") fail(path, "expected a NRRD file (.nrrd or .nhdr)", StatusCode::unsupported);
  check_data_files(path);
  std::lock_guard<std::mutex> lock(teem_mutex());
  nrrd_.reset(nrrdNew());
  IoState io;
  nrrdIoStateSet(io.nio, nrrdIoStateSkipData, AIR_TRUE);
  if (nrrdLoad(nr(nrrd_.get()), path.c_str(), io.nio) != 0) {
    std::string msg = "not a readable NRRD header: ";
    msg.append(teem_message());
    fail(path, msg, StatusCode::parse_error);
  }
  const Nrrd* n = nr(nrrd_.get());
  if (n->space == nrrdSpaceLeftPosteriorSuperior) lps_ = true;
  std::vector<std::uint64_t> factors;
  for (unsigned a = 0; a < n->dim; ++a) {
    NrrdAxis ax;
    ax.size = n->axis[a].size;
    ax.kind = n->axis[a].kind;
    if (n->spaceDim == 3 && std::isfinite(n->axis[a].spaceDirection[0])) {
      ax.has_direction = true;
      ax.direction = Eigen::Vector3d(n->axis[a].spaceDirection[0], n->axis[a].spaceDirection[1], n->axis[a].spaceDirection[2]);
      if (lps_) ax.direction = lps_to_ras * ax.direction;
    }
    if (ax.size < 1) fail(path, "an axis has size 0", StatusCode::parse_error);
    factors.push_back(ax.size);
    axes_.push_back(ax);
  }
  factors.push_back(nrrdTypeSize[n->type]);
  checked_bytes(path, factors, "the data");
  elements_ = 1;
  for (const NrrdAxis& ax : axes_) elements_ *= ax.size;
}

NrrdFile::~NrrdFile() = default;

void NrrdFile::release(void* nrrd) { nrrdNuke(nr(nrrd)); }

std::vector<int> NrrdFile::space_axes() const {
  std::vector<int> s;
  for (std::size_t a = 0; a < axes_.size(); ++a)
    if (axes_[a].has_direction) s.push_back(int(a));
  return s;
}

Eigen::Matrix4d NrrdFile::voxel_to_world() const {
  const Nrrd* n = nr(nrrd_.get());
  if (n->spaceDim != 3)
    fail(path_, "no 3D space (expected \"space: right-anterior-superior\" or \"left-posterior-superior\" with space directions)",
         StatusCode::unsupported);
  // scanner-xyz is the scanner's frame: LPS only for a patient lying head first, face up
  // (nrrdEnums.h), which the file does not say; refused rather than guessed.
  if (n->space != nrrdSpaceRightAnteriorSuperior && !lps_)
    fail(path_, "space is not right-anterior-superior or left-posterior-superior; cannot place it in RAS world",
         StatusCode::unsupported);
  const std::vector<int> s = space_axes();
  if (s.size() != 3) fail(path_, "expected exactly three axes with space directions", StatusCode::unsupported);
  Eigen::Matrix4d a = Eigen::Matrix4d::Identity();
  for (int c = 0; c < 3; ++c) a.block<3, 1>(0, c) = axes_[s[c]].direction;
  Eigen::Vector3d origin(n->spaceOrigin[0], n->spaceOrigin[1], n->spaceOrigin[2]);
  if (!origin.allFinite()) origin.setZero();  // teem leaves NaN when the header has no origin
  a.block<3, 1>(0, 3) = lps_ ? Eigen::Vector3d(lps_to_ras * origin) : origin;
  check_affine(path_, a);
  return a;
}

Eigen::Matrix3d NrrdFile::measurement_to_world() const {
  const Nrrd* n = nr(nrrd_.get());
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  if (n->spaceDim == 3 && std::isfinite(n->measurementFrame[0][0])) {
    for (int col = 0; col < 3; ++col)
      for (int row = 0; row < 3; ++row) m(row, col) = n->measurementFrame[col][row];  // teem: [column][row]
    if (!m.allFinite() || std::abs(m.determinant()) < 1e-6) fail(path_, "the measurement frame is singular or not finite");
  }
  return lps_ ? Eigen::Matrix3d(lps_to_ras * m) : m;
}

void NrrdFile::load() {
  std::lock_guard<std::mutex> lock(teem_mutex());
  IoState io;
  nrrd_.reset(nrrdNew());
  if (nrrdLoad(nr(nrrd_.get()), path_.c_str(), io.nio) != 0) {
    std::string msg = "cannot read the data: ";
    msg.append(teem_message());
    fail(path_, msg, StatusCode::parse_error);
  }
  // The header was read again with the data: it must still say what the checks above accepted.
  std::uint64_t count = nrrdElementNumber(nr(nrrd_.get()));
  if (count != elements_ || nr(nrrd_.get())->dim != axes_.size()) fail(path_, "the file changed while it was read", StatusCode::io_error);
}

double NrrdFile::value(std::size_t index) const { return nrrdDLookup[nr(nrrd_.get())->type](nr(nrrd_.get())->data, index); }

bool looks_like_nrrd(const std::filesystem::path& path, bool* tensor) {
  try {
    NrrdFile f(path);
    if (tensor) {
      *tensor = false;
      for (const NrrdAxis& a : f.axes())
        if (a.kind == nrrdKind3DSymMatrix || a.kind == nrrdKind3DMaskedSymMatrix) *tensor = true;
    }
    return true;
  } catch (...) {
    return false;
  }
}

void write_nrrd_float(const std::filesystem::path& path, const std::vector<std::uint64_t>& sizes,
                      const std::vector<int>& kinds, const std::vector<float>& data, const Eigen::Matrix4d& affine,
                      bool measurement_frame) {
  quiet_teem();
  const std::string suffix = format_suffix(path);
  if (suffix != ".nrrd" && suffix != ".nhdr") fail(path, "NRRD output must end in .nrrd or .nhdr", StatusCode::unsupported);
  check_affine(path, affine);
  StagedOutput stage(path);
  const std::filesystem::path staged = stage.staged(path.filename().string());
  std::unique_lock<std::mutex> lock(teem_mutex());
  Nrrd* n = nrrdNew();
  struct Nix { Nrrd* p; ~Nix() { nrrdNix(p); } } guard{n};  // nrrdNix leaves our data alone
  std::vector<size_t> sz(sizes.begin(), sizes.end());
  if (nrrdWrap_nva(n, const_cast<float*>(data.data()), nrrdTypeFloat, unsigned(sizes.size()), sz.data()) != 0 ||
      nrrdSpaceSet(n, nrrdSpaceRightAnteriorSuperior) != 0) {
    std::string msg = "teem refused the volume: ";
    msg.append(teem_message());
    fail(path, msg, StatusCode::internal);
  }
  int space = 0;
  for (std::size_t a = 0; a < sizes.size(); ++a) {
    n->axis[a].kind = kinds[a];
    if (kinds[a] == nrrdKindSpace) {
      for (int r = 0; r < 3; ++r) n->axis[a].spaceDirection[r] = affine(r, space);
      ++space;
    } else {
      for (int r = 0; r < 3; ++r) n->axis[a].spaceDirection[r] = AIR_NAN;
    }
  }
  double origin[3] = {affine(0, 3), affine(1, 3), affine(2, 3)};
  nrrdSpaceOriginSet(n, origin);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) n->measurementFrame[c][r] = measurement_frame ? (r == c ? 1.0 : 0.0) : AIR_NAN;
  IoState io;
  if (nrrdSave(staged.c_str(), n, io.nio) != 0) {
    std::string msg = "cannot write: ";
    msg.append(teem_message());
    fail(path, msg, StatusCode::io_error);
  }
  lock.unlock();
  stage.commit();
}

}  // namespace tessera::io::dti_detail
