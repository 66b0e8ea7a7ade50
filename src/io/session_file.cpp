#include "tessera/io/session_file.hpp"

#include <cmath>

#include "tessera/core/status.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/input_file.hpp"
#include "tessera/mol/selection/selection.hpp"

namespace tessera::io {

using nlohmann::json;

namespace {

SourceLocation location_of(std::string_view text, std::size_t byte, const std::string& name) {
  SourceLocation loc{name, 1, 1};
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') { ++loc.line; loc.column = 1; } else { ++loc.column; }
  }
  return loc;
}

/// A value's allowed range. The one place session limits live until the parameter tables of core
/// drive them (docs/reliability.md lists them).
struct Range {
  double lo, hi;
  bool integer = false;
  bool lo_open = false;  // (lo, hi] instead of [lo, hi]
};

class Checker {
 public:
  explicit Checker(const std::string& name) : name_(name) {}
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(StatusCode::invalid_input, name_ + ": " + key + ": " + what);
  }
  static std::string shown(const json& v) { return shorten_for_message(v.dump(), 40); }
  static std::string range_text(const Range& r) {
    auto num = [](double x) { char b[32]; std::snprintf(b, sizeof b, "%g", x); return std::string(b); };
    return std::string(r.lo_open ? "(" : "[") + num(r.lo) + ", " + num(r.hi) + "]";
  }
  void number(const json& v, const std::string& key, const Range& r) const {
    const std::string expected = std::string("expected ") + (r.integer ? "an integer" : "a number") + " in " + range_text(r);
    if (!v.is_number() || (r.integer && !v.is_number_integer())) fail(key, expected + ", got " + shown(v));
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < r.lo || x > r.hi || (r.lo_open && x <= r.lo)) fail(key, expected + ", got " + shown(v));
  }
  void optional_number(const json& obj, const char* k, const std::string& path, const Range& r) const {
    if (obj.contains(k)) number(obj[k], path + k, r);
  }
  void numbers(const json& obj, const char* k, const std::string& path, std::size_t n_lo, std::size_t n_hi, const Range& r) const {
    if (!obj.contains(k)) return;
    const json& v = obj[k];
    if (!v.is_array() || v.size() < n_lo || v.size() > n_hi)
      fail(path + k, "expected " + (n_lo == n_hi ? std::to_string(n_lo) : std::to_string(n_lo) + " to " + std::to_string(n_hi)) + " numbers, got " + shown(v));
    for (std::size_t i = 0; i < v.size(); ++i) number(v[i], path + k + "[" + std::to_string(i) + "]", r);
  }
  void object(const json& obj, const char* k, const std::string& path) const {
    if (obj.contains(k) && !obj[k].is_object()) fail(path + k, "expected an object, got " + shown(obj[k]));
  }
  void string(const json& obj, const char* k, const std::string& path) const {
    if (obj.contains(k) && !obj[k].is_string()) fail(path + k, "expected a string, got " + shown(obj[k]));
  }
  void boolean(const json& obj, const char* k, const std::string& path) const {
    if (obj.contains(k) && !obj[k].is_boolean()) fail(path + k, "expected true or false, got " + shown(obj[k]));
  }
  void selection(const json& obj, const char* k, const std::string& path) const {
    string(obj, k, path);
    if (!obj.contains(k)) return;
    const std::string text = obj[k].get<std::string>();
    if (text.empty() || text == "all") return;
    try {
      mol::Selection check(text);
    } catch (const Error& e) {
      fail(path + k, std::string("bad selection \"") + shorten_for_message(text, 60) + "\": " + e.what());
    }
  }

 private:
  const std::string& name_;
};

constexpr Range kViewportPx{1, 16384, true};
constexpr Range kColour{0, 255, true};
constexpr Range kCoordinate{-1e15, 1e15};
constexpr Range kDistance{0, 1e12, false, true};
constexpr Range kUnitQuaternion{-1e6, 1e6};
constexpr Range kFovDeg{1, 179};
constexpr Range kScale{0, 100, false, true};      // radius_scale, ball_scale
constexpr Range kRadiusAngstrom{0, 100};          // probe_radius, bond_radius
constexpr Range kEdgeWidthPx{0, 64};
constexpr Range kFrame{0, 2147483647, true};
constexpr Range kMetricValue{-1e300, 1e300};

}  // namespace

void check_session_values(const json& s, const std::string& name) {
  const Checker c(name);
  c.string(s, "workspace", "");
  c.object(s, "viewport", "");
  if (s.contains("viewport")) {
    c.optional_number(s["viewport"], "width", "viewport.", kViewportPx);
    c.optional_number(s["viewport"], "height", "viewport.", kViewportPx);
  }
  c.numbers(s, "background", "", 3, 4, kColour);
  c.object(s, "camera", "");
  if (s.contains("camera")) {
    const json& cam = s["camera"];
    c.numbers(cam, "target", "camera.", 3, 3, kCoordinate);
    c.optional_number(cam, "distance", "camera.", kDistance);
    c.numbers(cam, "rotation", "camera.", 4, 4, kUnitQuaternion);
    if (cam.contains("rotation")) {
      double n = 0;
      for (const auto& q : cam["rotation"]) n += q.get<double>() * q.get<double>();
      if (!(n > 1e-12)) c.fail("camera.rotation", "expected a quaternion of non-zero length, got " + Checker::shown(cam["rotation"]));
    }
    c.optional_number(cam, "fov_y_deg", "camera.", kFovDeg);
    c.string(cam, "projection", "camera.");
    c.string(cam, "view", "camera.");
    c.boolean(cam, "fit", "camera.");
  }
  for (const char* ws : {"fe", "mol"}) {
    if (!s.contains(ws)) continue;
    c.object(s, ws, "");
    const json& w = s[ws];
    if (!w.contains("documents")) continue;
    if (!w["documents"].is_array()) c.fail(std::string(ws) + ".documents", "expected an array, got " + Checker::shown(w["documents"]));
    for (std::size_t i = 0; i < w["documents"].size(); ++i) {
      const json& d = w["documents"][i];
      const std::string path = std::string(ws) + ".documents[" + std::to_string(i) + "].";
      if (!d.is_object()) c.fail(path.substr(0, path.size() - 1), "expected an object, got " + Checker::shown(d));
      c.string(d, "path", path);
      c.boolean(d, "visible", path);
      c.optional_number(d, "edge_width_px", path, kEdgeWidthPx);
      c.numbers(d, "range", path, 2, 2, kMetricValue);
      c.numbers(d, "color", path, 3, 4, kColour);
      c.numbers(d, "edge_color", path, 3, 4, kColour);
      c.optional_number(d, "frame", path, kFrame);
      c.selection(d, "align", path);
      c.string(d, "trajectory", path);
      for (const char* k : {"shading", "color_by", "metric", "kind"}) c.string(d, k, path);
      for (const char* k : {"edges", "highlight_failing", "warp_diagonals", "boundary_edges", "nonmanifold_edges", "make_whole"}) c.boolean(d, k, path);
      c.numbers(d, "hidden_parts", path, 0, 1u << 24, Range{-9.2e18, 9.2e18, true});
      c.numbers(d, "isolated_parts", path, 0, 1u << 24, Range{-9.2e18, 9.2e18, true});
      c.object(d, "rmsf", path);
      c.object(d, "quality_profile", path);
      if (!d.contains("representations")) continue;
      if (!d["representations"].is_array()) c.fail(path + "representations", "expected an array, got " + Checker::shown(d["representations"]));
      for (std::size_t k = 0; k < d["representations"].size(); ++k) {
        const json& r = d["representations"][k];
        const std::string rp = path + "representations[" + std::to_string(k) + "].";
        if (!r.is_object()) c.fail(rp.substr(0, rp.size() - 1), "expected an object, got " + Checker::shown(r));
        c.string(r, "type", rp);
        c.string(r, "color", rp);
        c.selection(r, "selection", rp);
        c.optional_number(r, "radius_scale", rp, kScale);
        c.optional_number(r, "ball_scale", rp, kScale);
        c.optional_number(r, "probe_radius", rp, kRadiusAngstrom);
        c.optional_number(r, "bond_radius", rp, kRadiusAngstrom);
        c.boolean(r, "visible", rp);
      }
    }
  }
}

json parse_session_text(std::string_view text, const std::string& name) {
  check_json_depth(text, name);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann reports the byte after the offending token; map it to line:column.
    std::string what = e.what();
    auto pos = what.find("]: ");
    throw ParseError(location_of(text, e.byte > 0 ? e.byte - 1 : 0, name),
                     "session is not valid JSON: " + shorten_for_message(pos == std::string::npos ? what : what.substr(pos + 3), 200));
  } catch (const std::exception& e) {
    throw Error(StatusCode::parse_error, user_message(e, name));
  }
  if (!doc.is_object() || !doc.contains("format") || !doc["format"].is_string() || doc["format"].get<std::string>() != kSessionFormat)
    throw Error(StatusCode::invalid_input, name + ": not a tessera session (expected \"format\": \"" + kSessionFormat + "\")");
  if (!doc.contains("version") || !doc["version"].is_number_integer())
    throw Error(StatusCode::invalid_input, name + ": session has no integer \"version\"");
  const auto v = doc["version"].get<std::int64_t>();
  if (v > kSessionVersion)
    throw Error(StatusCode::unsupported, name + ": session version " + std::to_string(v) + " is newer than this tessera understands (" +
                                             std::to_string(kSessionVersion) + ")");
  check_session_values(doc, name);
  return doc;
}

json read_session_file(const std::filesystem::path& path) {
  return parse_session_text(read_input_file(path, max_json_input_bytes), path.string());
}

void write_session_file(const std::filesystem::path& path, json session) {
  session["format"] = kSessionFormat;
  session["version"] = kSessionVersion;
  write_file_atomic(path, session.dump(2) + "\n");
}

}  // namespace tessera::io
