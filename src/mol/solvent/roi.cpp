#include "tessera/mol/solvent/roi.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "tessera/core/status.hpp"

namespace tessera::mol {

const char* to_string(RoiKind k) {
  switch (k) {
    case RoiKind::sphere: return "sphere";
    case RoiKind::box: return "box";
    case RoiKind::cylinder: return "cylinder";
    case RoiKind::points: return "points";
    case RoiKind::selection: return "selection";
  }
  return "?";
}

Roi Roi::sphere(glm::dvec3 centre, double radius) {
  Roi r;
  r.kind_ = RoiKind::sphere;
  r.a_ = centre;
  r.radius_ = radius;
  r.reach_ = radius;
  return r;
}

Roi Roi::box(glm::dvec3 lo, glm::dvec3 hi) {
  Roi r;
  r.kind_ = RoiKind::box;
  r.a_ = glm::min(lo, hi);
  r.b_ = glm::max(lo, hi);
  r.reach_ = 0.5 * glm::length(r.b_ - r.a_);
  return r;
}

Roi Roi::cylinder(glm::dvec3 a, glm::dvec3 b, double radius) {
  Roi r;
  r.kind_ = RoiKind::cylinder;
  r.a_ = a;
  r.b_ = b;
  r.radius_ = radius;
  r.reach_ = std::sqrt(0.25 * glm::dot(b - a, b - a) + radius * radius);
  return r;
}

Roi Roi::points(std::vector<glm::dvec3> points, double radius) {
  Roi r;
  r.kind_ = RoiKind::points;
  r.points_ = std::move(points);
  r.radius_ = radius;
  r.reach_ = radius;
  return r;
}

Roi Roi::selection(std::string text) {
  Roi r;
  r.kind_ = RoiKind::selection;
  r.selection_ = std::make_shared<const Selection>(std::move(text));
  return r;
}

bool Roi::inside_plain(const glm::dvec3& p) const {
  switch (kind_) {
    case RoiKind::sphere: {
      const glm::dvec3 d = p - a_;
      return glm::dot(d, d) <= radius_ * radius_;
    }
    case RoiKind::box:
      return p.x >= a_.x && p.y >= a_.y && p.z >= a_.z && p.x <= b_.x && p.y <= b_.y && p.z <= b_.z;
    case RoiKind::cylinder: {
      const glm::dvec3 axis = b_ - a_;
      const double len2 = glm::dot(axis, axis);
      if (len2 <= 0.0) return false;
      const double t = glm::dot(p - a_, axis) / len2;
      if (t < 0.0 || t > 1.0) return false;
      const glm::dvec3 radial = p - (a_ + t * axis);
      return glm::dot(radial, radial) <= radius_ * radius_;
    }
    default: return false;
  }
}

// d = p - centre. When the region reaches less than half the cell's narrowest width from its
// centre, an image inside is the unique minimum image, which the reduction finds; otherwise every
// neighbouring image of the reduced displacement is tried.
bool Roi::inside_images(const glm::dvec3& centre, const glm::dvec3& d, const PeriodicCell& cell) const {
  if (!cell.present()) return inside_plain(centre + d);
  const glm::dvec3 e = cell.reduce(d);
  if (reach_ < cell.half_width()) return inside_plain(centre + e);
  const glm::dmat3& m = cell.vectors();
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k)
        if (inside_plain(centre + e + double(i) * m[0] + double(j) * m[1] + double(k) * m[2])) return true;
  return false;
}

bool Roi::contains(const glm::dvec3& p, const PeriodicCell& cell) const {
  if (kind_ == RoiKind::points) {
    const double r2 = radius_ * radius_;
    for (const glm::dvec3& q : points_) {
      glm::dvec3 d = cell.reduce(p - q);
      if (cell.present() && reach_ >= cell.half_width()) d = cell.minimum_image(d);
      if (glm::dot(d, d) <= r2) return true;
    }
    return false;
  }
  if (kind_ == RoiKind::selection) return false;
  const glm::dvec3 centre = kind_ == RoiKind::sphere ? a_ : 0.5 * (a_ + b_);
  return inside_images(centre, p - centre, cell);
}

bool Roi::bounds(glm::dvec3& lo, glm::dvec3& hi) const {
  switch (kind_) {
    case RoiKind::sphere: lo = a_ - radius_; hi = a_ + radius_; return true;
    case RoiKind::box: lo = a_; hi = b_; return true;
    case RoiKind::cylinder: lo = glm::min(a_, b_) - radius_; hi = glm::max(a_, b_) + radius_; return true;
    case RoiKind::points: {
      if (points_.empty()) return false;
      lo = glm::dvec3(std::numeric_limits<double>::max());
      hi = -lo;
      for (const auto& q : points_) lo = glm::min(lo, q - radius_), hi = glm::max(hi, q + radius_);
      return true;
    }
    case RoiKind::selection: return false;
  }
  return false;
}

std::string Roi::describe() const {
  std::ostringstream s;
  auto v = [&](const glm::dvec3& p) { s << "(" << p.x << ", " << p.y << ", " << p.z << ")"; };
  s << to_string(kind_) << " ";
  switch (kind_) {
    case RoiKind::sphere: v(a_); s << " r " << radius_ << " Å"; break;
    case RoiKind::box: v(a_); s << " to "; v(b_); break;
    case RoiKind::cylinder: v(a_); s << " to "; v(b_); s << " r " << radius_ << " Å"; break;
    case RoiKind::points: s << points_.size() << " points r " << radius_ << " Å"; break;
    case RoiKind::selection: s << "\"" << selection_->text() << "\""; break;
  }
  return s.str();
}

namespace {

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

// `where` opens the message: "ROI \"spec\"" for a spec, "file:line" for a points file.
double number(const std::string& word, const std::string& where, const char* expected) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(word, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != word.size() || !std::isfinite(v))
    throw Error(StatusCode::invalid_input, where + ": \"" + word + "\" is not a number; expected " + expected);
  return v;
}

void need(const std::vector<std::string>& w, std::size_t n, const std::string& spec, const char* expected) {
  if (w.size() != n)
    throw Error(StatusCode::invalid_input, "ROI \"" + spec + "\": " + std::to_string(w.size() - 1) +
                                               " values given; expected " + expected);
}

double radius(const std::string& word, const std::string& spec, const char* expected) {
  const double r = number(word, "ROI \"" + spec + "\"", expected);
  if (r <= 0.0) throw Error(StatusCode::invalid_input, "ROI \"" + spec + "\": the radius must be > 0 Å (got " + word + ")");
  return r;
}

}  // namespace

std::vector<glm::dvec3> parse_points_text(const std::string& text, const std::string& where) {
  std::vector<glm::dvec3> pts;
  std::istringstream in(text);
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (auto h = line.find('#'); h != std::string::npos) line.resize(h);
    const auto w = words(line);
    if (w.empty()) continue;
    const std::string at = where + ":" + std::to_string(line_no);
    if (w.size() != 3) throw Error(StatusCode::invalid_input, at + ": expected \"x y z\", got " + std::to_string(w.size()) + " values");
    glm::dvec3 p;
    for (int k = 0; k < 3; ++k) p[k] = number(w[std::size_t(k)], at, "x y z in Å");
    pts.push_back(p);
  }
  if (pts.empty()) throw Error(StatusCode::invalid_input, where + ": no points (expected one \"x y z\" per line)");
  return pts;
}

Roi parse_roi(const std::string& spec, const std::function<std::string(const std::string& path)>& read_file) {
  const auto w = words(spec);
  if (w.empty()) throw Error(StatusCode::invalid_input, "ROI spec is empty; expected sphere, box, cylinder, points or a selection");
  auto vec = [&](std::size_t i, const char* e) {
    const std::string where = "ROI \"" + spec + "\"";
    return glm::dvec3(number(w[i], where, e), number(w[i + 1], where, e), number(w[i + 2], where, e));
  };
  if (w[0] == "sphere") {
    const char* e = "\"sphere x y z r\" (Å)";
    need(w, 5, spec, e);
    return Roi::sphere(vec(1, e), radius(w[4], spec, e));
  }
  if (w[0] == "box") {
    const char* e = "\"box x0 y0 z0 x1 y1 z1\" (Å)";
    need(w, 7, spec, e);
    const glm::dvec3 lo = vec(1, e), hi = vec(4, e);
    if (lo.x == hi.x || lo.y == hi.y || lo.z == hi.z)
      throw Error(StatusCode::invalid_input, "ROI \"" + spec + "\": the box is flat; expected " + e);
    return Roi::box(lo, hi);
  }
  if (w[0] == "cylinder") {
    const char* e = "\"cylinder x0 y0 z0 x1 y1 z1 r\" (Å)";
    need(w, 8, spec, e);
    const glm::dvec3 a = vec(1, e), b = vec(4, e);
    if (a == b) throw Error(StatusCode::invalid_input, "ROI \"" + spec + "\": the cylinder's two ends coincide; expected " + e);
    return Roi::cylinder(a, b, radius(w[7], spec, e));
  }
  if (w[0] == "points") {
    const char* e = "\"points FILE r\" (FILE: one \"x y z\" per line, Å)";
    need(w, 3, spec, e);
    const double r = radius(w[2], spec, e);
    if (!read_file) throw Error(StatusCode::unsupported, "ROI \"" + spec + "\": no way to read a points file here");
    std::string text;
    try {
      text = read_file(w[1]);
    } catch (const Error& err) {
      throw Error(StatusCode::io_error, "ROI \"" + spec + "\": cannot open points file " + w[1] + " (" + err.what() + ")");
    }
    return Roi::points(parse_points_text(text, w[1]), r);
  }
  try {
    return Roi::selection(spec);
  } catch (const ParseError& err) {
    throw Error(StatusCode::invalid_input, std::string("ROI \"") + spec +
                                               "\" is neither sphere/box/cylinder/points nor a valid selection: " + err.what());
  }
}

}  // namespace tessera::mol
