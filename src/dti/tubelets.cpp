#include "tessera/dti/tubelets.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "tessera/dti/tensor_math.hpp"

namespace tessera::dti {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The ellipse of one track point, in the plane normal to its joint tangent: the tensor's frame
// turned (minimal rotation, thesis §3.7.3) so e1 lies along the tangent.
struct JointEllipse {
  Eigen::Vector3d tangent, axis1;  // axis1: the direction of semi-axis a (from e2), normal to the tangent
  double a = 0, b = 0;             // semi-axes from l2 and l3
  Rgba color = 0;
};

double wrap_half_turn(double rho) {  // into (-pi/2, pi/2]: an ellipse is symmetric under a half turn
  rho = std::remainder(rho, kPi);
  return rho <= -0.5 * kPi ? rho + kPi : rho;
}

double radius_of(double eigenvalue, double reference, const TubeletParams& p) {
  const double v = reference > 0 ? std::max(eigenvalue, 0.0) / reference : 0.0;
  const double f = p.mapping == RadiusMapping::sqrt_eigenvalue ? std::sqrt(v) : v;
  return std::max(p.radius_scale * f, p.min_radius);
}

// How far a plane through an ellipse centre with local outward normal n reaches along x over
// the ellipse (semi-axes a, b turned by rho about x): its support in the yz plane over |n.x|.
// Exact for any plane; the thesis' r_tmp tan(beta) is the same for its two special planes.
double cut_reach(const Eigen::Vector3d& n, double a, double b, double rho) {
  const double na = n.y() * std::cos(rho) + n.z() * std::sin(rho);
  const double nb = -n.y() * std::sin(rho) + n.z() * std::cos(rho);
  return std::sqrt(a * a * na * na + b * b * nb * nb) / std::max(std::abs(n.x()), 1e-6);
}

// Points of one track without repeats (a zero-length segment has no axis).
std::vector<std::size_t> distinct_points(const Tracks& tracks, std::size_t t) {
  std::vector<std::size_t> ids;
  for (std::uint64_t i = tracks.offsets[t]; i < tracks.offsets[t + 1]; ++i)
    if (ids.empty() || (tracks.points[i] - tracks.points[ids.back()]).norm() > 1e-6f) ids.push_back(std::size_t(i));
  return ids;
}

void add_track(const Tracks& tracks, std::span<const Tensor6> tensors, std::span<const std::size_t> ids, double l_ref,
               const TubeletParams& p, std::vector<Tubelet>& out) {
  const std::size_t n = ids.size();
  std::vector<Eigen::Vector3d> pos(n), seg(n - 1);
  for (std::size_t i = 0; i < n; ++i) pos[i] = tracks.points[ids[i]].cast<double>();
  for (std::size_t k = 0; k + 1 < n; ++k) seg[k] = (pos[k + 1] - pos[k]).normalized();
  std::vector<JointEllipse> joint(n);
  for (std::size_t j = 0; j < n; ++j) {
    // The joint tangent bisects the two segments, so the cutting plane normal to it is the
    // mirror plane between the two tubelets (docs/tubelets.md "Joints").
    Eigen::Vector3d t = j == 0 ? seg[0] : j == n - 1 ? seg[n - 2] : seg[j - 1] + seg[j];
    t = t.norm() > 1e-9 ? t.normalized() : seg[j - 1];
    const Eigensystem es = eigensystem(tensors[ids[j]]);
    Eigen::Vector3d e1 = es.vectors.col(0), e2 = es.vectors.col(1);
    if (e1.dot(t) < 0) e1 = -e1;  // with e3 flipped too the frame stays right-handed; e3 is not needed
    const Eigen::Vector3d axis1 = Eigen::Quaterniond::FromTwoVectors(e1, t) * e2;
    joint[j] = {t, (axis1 - axis1.dot(t) * t).normalized(), radius_of(es.values[1], l_ref, p),
                radius_of(es.values[2], l_ref, p), tensor_color(tensors[ids[j]], p.coloring)};
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const JointEllipse& L = joint[k];
    const JointEllipse& R = joint[k + 1];
    const Eigen::Vector3d x = seg[k];
    // Both end ellipses are carried from their joint planes onto the plane normal to x by the
    // minimal rotation, which is the mirror at the joint restricted to that plane.
    const Eigen::Vector3d y = (Eigen::Quaterniond::FromTwoVectors(L.tangent, x) * L.axis1).normalized();
    const Eigen::Vector3d z = x.cross(y).normalized();
    const Eigen::Vector3d u = Eigen::Quaterniond::FromTwoVectors(R.tangent, x) * R.axis1;
    Eigen::Matrix3d frame;
    frame << x, z.cross(x), z;
    Tubelet tb;
    tb.center = 0.5 * (pos[k] + pos[k + 1]);
    tb.orientation = Eigen::Quaterniond(frame).normalized();
    tb.length = (pos[k + 1] - pos[k]).norm();
    tb.r1_left = L.a;
    tb.r2_left = L.b;
    tb.r1_right = R.a;
    tb.r2_right = R.b;
    tb.rho_right = wrap_half_turn(std::atan2(u.dot(z), u.dot(frame.col(1))));
    tb.normal_left = frame.transpose() * -L.tangent;
    tb.normal_right = frame.transpose() * R.tangent;
    tb.dl_left = cut_reach(tb.normal_left, L.a, L.b, 0.0);
    tb.dl_right = cut_reach(tb.normal_right, R.a, R.b, tb.rho_right);
    tb.color_left = L.color;
    tb.color_right = R.color;
    out.push_back(tb);
  }
}

}  // namespace

Rgba tensor_color(const Tensor6& tensor, TubeletColoring coloring) {
  const Eigensystem es = eigensystem(tensor);
  if (coloring == TubeletColoring::direction) {
    const Eigen::Vector3d c = es.vectors.col(0).cwiseAbs();
    return pack_rgbaf(float(c.x()), float(c.y()), float(c.z()));
  }
  const Westin w = westin(es.values);
  // linear green (0,1,0), planar yellow (1,1,0), spherical red (1,0,0)
  return pack_rgbaf(float(w.planar + w.spherical), float(w.linear + w.planar), 0.0f);
}

std::vector<Tubelet> build_tubelets(const Tracks& tracks, std::span<const Tensor6> tensors, const TubeletParams& p) {
  std::vector<Tubelet> out;
  if (tensors.size() < tracks.points.size()) return out;
  double global_ref = 0;
  for (std::size_t i = 0; i < tracks.points.size(); ++i) global_ref = std::max(global_ref, eigensystem(tensors[i]).values[0]);
  for (std::size_t t = 0; t < tracks.track_count(); ++t) {
    const std::vector<std::size_t> ids = distinct_points(tracks, t);
    if (ids.size() < 2) continue;
    double ref = global_ref;
    if (p.normalisation == RadiusNormalisation::per_track) {
      ref = 0;
      for (std::size_t i : ids) ref = std::max(ref, eigensystem(tensors[i]).values[0]);
    }
    add_track(tracks, tensors, ids, ref, p, out);
  }
  return out;
}

TubeletArrays to_arrays(std::span<const Tubelet> tubelets, const glm::dvec3& origin) {
  TubeletArrays a;
  a.origin = origin;
  const auto v3 = [](const Eigen::Vector3d& v) { return glm::vec3(float(v.x()), float(v.y()), float(v.z())); };
  for (const Tubelet& t : tubelets) {
    const glm::dvec3 c(t.center.x(), t.center.y(), t.center.z());
    a.center_length.push_back(glm::vec4(glm::vec3(c - origin), float(t.length)));
    const Eigen::Quaterniond& q = t.orientation;
    a.orientation.push_back(glm::vec4(float(q.x()), float(q.y()), float(q.z()), float(q.w())));
    a.radii.push_back(glm::vec4(float(t.r1_left), float(t.r2_left), float(t.r1_right), float(t.r2_right)));
    a.plane_left.push_back(glm::vec4(v3(t.normal_left), float(t.dl_left)));
    a.plane_right.push_back(glm::vec4(v3(t.normal_right), float(t.dl_right)));
    a.rho_right.push_back(float(t.rho_right));
    a.colors.push_back(t.color_left);
    a.colors.push_back(t.color_right);
  }
  return a;
}

double tubelet_radius(const Tubelet& t, double x, double phi) {
  const double ql = -0.5 * t.length + t.dl_left, qr = 0.5 * t.length - t.dl_right;
  // A segment shorter than its two cuts has no interpolation range: each half keeps its end.
  const double s = qr - ql > 1e-12 ? std::clamp((x - ql) / (qr - ql), 0.0, 1.0) : (x < 0.5 * (ql + qr) ? 0.0 : 1.0);
  const double r1 = t.r1_left + s * (t.r1_right - t.r1_left), r2 = t.r2_left + s * (t.r2_right - t.r2_left);
  const double psi = phi - s * t.rho_right;
  // Eq. 3.7 with the squares the thesis' typesetting lost: y^2/r1^2 + z^2/r2^2 = 1 in polar form.
  const double c = std::cos(psi), sn = std::sin(psi);
  return r1 * r2 / std::sqrt(r2 * r2 * c * c + r1 * r1 * sn * sn);
}

double tubelet_radial_distance(const Tubelet& t, const Eigen::Vector3d& world) {
  const Eigen::Vector3d p = t.orientation.conjugate() * (world - t.center);
  return std::hypot(p.y(), p.z()) - tubelet_radius(t, p.x(), std::atan2(p.z(), p.y()));
}

bool tubelet_between_planes(const Tubelet& t, const Eigen::Vector3d& world, double tolerance) {
  const Eigen::Vector3d p = t.orientation.conjugate() * (world - t.center);
  const Eigen::Vector3d half(0.5 * t.length, 0, 0);
  return t.normal_left.dot(p + half) <= tolerance && t.normal_right.dot(p - half) <= tolerance;
}

StreamlineArrays build_streamlines(const Tracks& tracks, std::span<const Tensor6> tensors, TubeletColoring coloring,
                                   const glm::dvec3& origin) {
  StreamlineArrays s;
  s.origin = origin;
  if (tensors.size() < tracks.points.size()) return s;
  for (std::size_t t = 0; t < tracks.track_count(); ++t)
    for (std::uint64_t i = tracks.offsets[t]; i + 1 < tracks.offsets[t + 1]; ++i) {
      for (std::uint64_t k : {i, i + 1}) {
        const Eigen::Vector3f& q = tracks.points[k];
        s.positions.push_back(glm::vec3(glm::dvec3(q.x(), q.y(), q.z()) - origin));
      }
      const Rgba a = tensor_color(tensors[i], coloring), b = tensor_color(tensors[i + 1], coloring);
      s.colors.push_back(pack_rgba(std::uint8_t((red(a) + red(b)) / 2), std::uint8_t((green(a) + green(b)) / 2),
                                   std::uint8_t((blue(a) + blue(b)) / 2)));
    }
  return s;
}

}  // namespace tessera::dti
