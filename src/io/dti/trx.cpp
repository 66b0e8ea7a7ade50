#include "tessera/io/dti/trx.hpp"

#include <zip.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/dti/dti_common.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io::dti {
namespace {

using namespace dti_detail;

struct Archive {
  zip_t* z = nullptr;
  ~Archive() {
    if (z) zip_discard(z);
  }
};

std::string zip_message(int code) {
  zip_error_t e;
  zip_error_init_with_code(&e, code);
  std::string s = zip_error_strerror(&e);
  zip_error_fini(&e);
  return s;
}

float half_to_float(std::uint16_t h) {
  const int sign = (h >> 15) & 1, exp = (h >> 10) & 0x1f, frac = h & 0x3ff;
  float v;
  if (exp == 0) v = std::ldexp(float(frac), -24);
  else if (exp == 31) v = frac ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
  else v = std::ldexp(float(frac | 0x400), exp - 25);
  return sign ? -v : v;
}

// Reads entry `index` whole; its size was checked against the header and the limit before.
std::vector<unsigned char> read_entry(const std::filesystem::path& path, zip_t* z, zip_uint64_t index, std::uint64_t size,
                                      const std::string& name) {
  std::vector<unsigned char> data(size);
  zip_file_t* f = zip_fopen_index(z, index, 0);
  if (!f) {
    std::string msg = "cannot open ";
    msg.append(name);
    msg.append(" in the archive: ");
    msg.append(zip_strerror(z));
    fail(path, msg, StatusCode::parse_error);
  }
  const zip_int64_t got = size ? zip_fread(f, data.data(), size) : 0;
  std::string err = got < 0 ? zip_file_strerror(f) : "";
  zip_fclose(f);
  if (got < 0 || std::uint64_t(got) != size) {
    std::string msg = "cannot read ";
    msg.append(name);
    msg.append(": ");
    msg.append(got < 0 ? err : std::string("shorter than its directory entry says"));
    fail(path, msg, StatusCode::parse_error);
  }
  return data;
}

std::uint64_t json_count(const std::filesystem::path& path, const nlohmann::json& h, const char* key) {
  if (!h.contains(key) || !h[key].is_number_integer() || h[key].get<long long>() < 0) {
    std::string msg = "header.json: ";
    msg.append(key);
    msg.append(" must be a non-negative integer");
    fail(path, msg, StatusCode::parse_error);
  }
  return h[key].get<std::uint64_t>();
}

}  // namespace

tessera::dti::Tracks read_trx(const std::filesystem::path& path) {
  const std::uint64_t file_size = check_input_file(path);
  Archive a;
  int err = 0;
  a.z = zip_open(path.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &err);
  if (!a.z) {
    std::string msg = "not a readable TRX (zip) archive: ";
    msg.append(zip_message(err));
    fail(path, msg, StatusCode::parse_error);
  }
  std::int64_t header_i = -1, pos_i = -1, off_i = -1;
  std::string pos_type, off_type;
  const zip_int64_t n = zip_get_num_entries(a.z, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    const char* c = zip_get_name(a.z, zip_uint64_t(i), 0);
    if (!c) continue;
    const std::string name = c;
    if (name == "header.json") header_i = i;
    else if (name.rfind("positions.3.", 0) == 0) { pos_i = i; pos_type = name.substr(12); }
    else if (name.rfind("offsets.", 0) == 0) { off_i = i; off_type = name.substr(8); }
  }
  if (header_i < 0 || pos_i < 0 || off_i < 0)
    fail(path, "a TRX archive needs header.json, positions.3.<type> and offsets.<type> at its top level", StatusCode::parse_error);
  const std::size_t pos_elem = pos_type == "float16" ? 2 : pos_type == "float32" ? 4 : pos_type == "float64" ? 8 : 0;
  const std::size_t off_elem = off_type == "uint32" ? 4 : off_type == "uint64" ? 8 : 0;
  if (!pos_elem) fail(path, "positions must be float16, float32 or float64", StatusCode::unsupported);
  if (!off_elem) fail(path, "offsets must be uint32 or uint64", StatusCode::unsupported);
  auto entry_size = [&](std::int64_t i) {
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(a.z, zip_uint64_t(i), 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE))
      fail(path, "cannot read the archive's directory", StatusCode::parse_error);
    // A directory entry can claim any size: bound it by what its compressed bytes (deflate
    // expands at most ~1032:1) and the file can hold before allocating for it.
    if ((st.valid & ZIP_STAT_COMP_SIZE) &&
        (st.comp_size > file_size || st.size / 1032 > st.comp_size + 64))
      fail(path, "an archive entry claims more data than the archive can hold", StatusCode::parse_error);
    return std::uint64_t(st.size);
  };
  const std::uint64_t header_size = entry_size(header_i);
  if (header_size > (1u << 20)) fail(path, "header.json is over 1 MiB", StatusCode::parse_error);
  const std::vector<unsigned char> hb = read_entry(path, a.z, zip_uint64_t(header_i), header_size, "header.json");
  nlohmann::json h = nlohmann::json::parse(hb.begin(), hb.end(), nullptr, false);
  if (h.is_discarded() || !h.is_object()) fail(path, "header.json is not a JSON object", StatusCode::parse_error);
  const std::uint64_t nv = json_count(path, h, "NB_VERTICES"), ns = json_count(path, h, "NB_STREAMLINES");
  tessera::dti::Tracks tracks;
  if (h.contains("DIMENSIONS")) {
    const auto& d = h["DIMENSIONS"];
    if (!d.is_array() || d.size() != 3) fail(path, "header.json: DIMENSIONS must be 3 integers", StatusCode::parse_error);
    for (int i = 0; i < 3; ++i) {
      if (!d[i].is_number_integer() || d[i].get<long long>() < 0 || d[i].get<long long>() > 0x7fffffff)
        fail(path, "header.json: DIMENSIONS must be 3 non-negative integers", StatusCode::parse_error);
      tracks.grid.dims[i] = d[i].get<int>();
    }
  }
  if (h.contains("VOXEL_TO_RASMM")) {
    const auto& m = h["VOXEL_TO_RASMM"];
    bool ok = m.is_array() && m.size() == 4;
    for (int r = 0; ok && r < 4; ++r) {
      ok = m[r].is_array() && m[r].size() == 4;
      for (int c = 0; ok && c < 4; ++c) {
        ok = m[r][c].is_number();
        if (ok) tracks.grid.voxel_to_world(r, c) = m[r][c].get<double>();
      }
    }
    if (!ok) fail(path, "header.json: VOXEL_TO_RASMM must be a 4x4 array of numbers", StatusCode::parse_error);
    check_affine(path, tracks.grid.voxel_to_world);
  }
  const std::uint64_t pos_bytes = checked_bytes(path, {nv, 3, pos_elem}, "NB_VERTICES positions");
  const std::uint64_t off_bytes = checked_bytes(path, {ns, off_elem}, "NB_STREAMLINES offsets");
  if (entry_size(pos_i) != pos_bytes || entry_size(off_i) != off_bytes)
    fail(path, "positions or offsets size does not match NB_VERTICES / NB_STREAMLINES in header.json", StatusCode::parse_error);
  const std::vector<unsigned char> ob = read_entry(path, a.z, zip_uint64_t(off_i), off_bytes, "offsets");
  tracks.offsets.clear();
  tracks.offsets.reserve(ns + 1);
  for (std::uint64_t t = 0; t < ns; ++t) {
    std::uint64_t o = 0;
    if (off_elem == 4) {
      std::uint32_t v;
      std::memcpy(&v, ob.data() + 4 * t, 4);
      o = v;
    } else {
      std::memcpy(&o, ob.data() + 8 * t, 8);
    }
    if ((t == 0 && o != 0) || (t > 0 && o < tracks.offsets.back()) || o > nv)
      fail(path, "offsets must start at 0, never decrease and stay within NB_VERTICES", StatusCode::parse_error);
    tracks.offsets.push_back(o);
  }
  if (ns == 0 && nv != 0) fail(path, "NB_STREAMLINES is 0 but NB_VERTICES is not", StatusCode::parse_error);
  tracks.offsets.push_back(nv);
  const std::vector<unsigned char> pb = read_entry(path, a.z, zip_uint64_t(pos_i), pos_bytes, "positions");
  tracks.points.resize(nv);
  for (std::uint64_t i = 0; i < nv; ++i) {
    for (int c = 0; c < 3; ++c) {
      const unsigned char* p = pb.data() + (3 * i + std::uint64_t(c)) * pos_elem;
      float v;
      if (pos_elem == 2) {
        std::uint16_t x;
        std::memcpy(&x, p, 2);
        v = half_to_float(x);
      } else if (pos_elem == 4) {
        std::memcpy(&v, p, 4);
      } else {
        double d;
        std::memcpy(&d, p, 8);
        v = float(d);
      }
      if (!std::isfinite(v)) {
        char msg[80];
        std::snprintf(msg, sizeof msg, "position %llu is not finite", static_cast<unsigned long long>(i + 1));
        fail(path, msg, StatusCode::parse_error);
      }
      tracks.points[i][c] = v;
    }
  }
  return tracks;
}

struct TrxWriter::State {
  std::filesystem::path path;
  tessera::dti::VolumeGrid grid;
  StagedOutput stage;
  std::ofstream positions, offsets;
  std::uint64_t vertices = 0, tracks = 0;
  bool closed = false;
  State(const std::filesystem::path& p, const tessera::dti::VolumeGrid& g) : path(p), grid(g), stage(p) {}
  void check(std::ostream& s) const {
    if (!s) fail(path, "cannot write the temporary track files (disk full?)", StatusCode::io_error);
  }
};

TrxWriter::TrxWriter(const std::filesystem::path& path, const tessera::dti::VolumeGrid& reference)
    : state_(std::make_unique<State>(path, reference)) {
  if (format_suffix(path) != ".trx") fail(path, "TRX output must end in .trx", StatusCode::unsupported);
  state_->positions.open(state_->stage.staged("positions.3.float32"), std::ios::binary);
  state_->offsets.open(state_->stage.staged("offsets.uint64"), std::ios::binary);
  state_->check(state_->positions);
  state_->check(state_->offsets);
}

TrxWriter::~TrxWriter() = default;  // StagedOutput removes what close() did not move

std::uint64_t TrxWriter::track_count() const { return state_->tracks; }

void TrxWriter::add(const std::vector<Eigen::Vector3f>& track) { add(track.data(), track.size()); }

void TrxWriter::add(const Eigen::Vector3f* points, std::size_t count) {
  if (state_->closed) fail(state_->path, "internal: track added after close()", StatusCode::internal);
  state_->offsets.write(reinterpret_cast<const char*>(&state_->vertices), 8);
  for (std::size_t i = 0; i < count; ++i) state_->positions.write(reinterpret_cast<const char*>(points[i].data()), 12);
  state_->vertices += count;
  ++state_->tracks;
  state_->check(state_->positions);
  state_->check(state_->offsets);
}

void TrxWriter::close() {
  State& s = *state_;
  if (s.closed) return;
  s.closed = true;
  s.positions.close();
  s.offsets.close();
  s.check(s.positions);
  s.check(s.offsets);
  nlohmann::json h;
  const auto& d = s.grid.dims;
  h["DIMENSIONS"] = {d[0], d[1], d[2]};
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) m.push_back({s.grid.voxel_to_world(r, 0), s.grid.voxel_to_world(r, 1), s.grid.voxel_to_world(r, 2),
                                           s.grid.voxel_to_world(r, 3)});
  h["VOXEL_TO_RASMM"] = m;
  h["NB_VERTICES"] = s.vertices;
  h["NB_STREAMLINES"] = s.tracks;
  {
    std::ofstream hf(s.stage.staged("header.json"), std::ios::binary);
    hf << h.dump(1) << '\n';
    s.check(hf);
  }
  const std::filesystem::path zip_path = s.stage.staged(s.path.filename().string());
  int err = 0;
  zip_t* z = zip_open(zip_path.c_str(), ZIP_CREATE | ZIP_EXCL, &err);
  if (!z) {
    std::string msg = "cannot create the archive: ";
    msg.append(zip_message(err));
    fail(s.path, msg, StatusCode::io_error);
  }
  for (const char* name : {"header.json", "positions.3.float32", "offsets.uint64"}) {
    zip_source_t* src = zip_source_file(z, s.stage.staged(name).c_str(), 0, -1);
    zip_int64_t idx = src ? zip_file_add(z, name, src, ZIP_FL_ENC_UTF_8) : -1;
    if (idx < 0) {
      if (src) zip_source_free(src);
      std::string msg = "cannot add ";
      msg.append(name);
      msg.append(" to the archive: ");
      msg.append(zip_strerror(z));
      zip_discard(z);
      fail(s.path, msg, StatusCode::io_error);
    }
    zip_set_file_compression(z, zip_uint64_t(idx), ZIP_CM_STORE, 0);  // TRX readers memory-map stored entries
  }
  if (zip_close(z) != 0) {
    std::string msg = "cannot write the archive: ";
    msg.append(zip_strerror(z));
    zip_discard(z);
    fail(s.path, msg, StatusCode::io_error);
  }
  for (const char* name : {"header.json", "positions.3.float32", "offsets.uint64"}) std::filesystem::remove(s.stage.staged(name));
  s.stage.commit();
}

void write_trx(const std::filesystem::path& path, const tessera::dti::Tracks& tracks) {
  TrxWriter w(path, tracks.grid);
  for (std::size_t t = 0; t < tracks.track_count(); ++t) w.add(tracks.points.data() + tracks.offsets[t], tracks.size(t));
  w.close();
}

}  // namespace tessera::io::dti
