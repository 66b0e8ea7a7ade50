#include "tessera/io/mol/pathline_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "tessera/io/atomic_file.hpp"

namespace tessera::io {

namespace {

/// One CGO list as Python source: `name = [` ... `]` with a primitive per line.
class CgoList {
 public:
  explicit CgoList(std::string& out, const std::string& var) : out_(out) {
    out_.append(var).append(" = [\n");
  }
  void cylinder(const glm::dvec3& a, const glm::dvec3& b, double r, const glm::vec3& ca, const glm::vec3& cb) {
    char buf[320];
    std::snprintf(buf, sizeof buf, "  CYLINDER, %.3f, %.3f, %.3f, %.3f, %.3f, %.3f, %.3f, %.3f, %.3f, %.3f, %.3f, %.3f, %.3f,\n", a.x,
                  a.y, a.z, b.x, b.y, b.z, r, ca.x, ca.y, ca.z, cb.x, cb.y, cb.z);
    out_.append(buf);
  }
  void sphere(const glm::dvec3& c, double r, const glm::vec3& colour) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "  COLOR, %.3f, %.3f, %.3f, SPHERE, %.3f, %.3f, %.3f, %.3f,\n", colour.x, colour.y, colour.z, c.x,
                  c.y, c.z, r);
    out_.append(buf);
  }
  void close() { out_.append("]\n"); }

 private:
  std::string& out_;
};

void load(std::string& out, const std::string& var, const std::string& object) {
  out.append("cmd.load_cgo(").append(var).append(", \"").append(object).append("\")\n");
}

void path_cylinders(CgoList& cgo, const PymolPath& p, const PymolPathlineScene& s) {
  const double last = double(std::max<std::size_t>(s.frame_count, 2) - 1);
  for (std::size_t k = 1; k < p.positions.size(); ++k) {
    const double t0 = double(p.first_frame + k - 1) / last, t1 = double(p.first_frame + k) / last;
    cgo.cylinder(glm::dvec3(p.positions[k - 1]), glm::dvec3(p.positions[k]), s.path_radius, pathline_time_colour(t0),
                 pathline_time_colour(t1));
  }
}

}  // namespace

glm::vec3 pathline_time_colour(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const glm::vec3 stops[4] = {{1, 0, 0}, {1, 1, 0}, {0, 1, 1}, {0, 0, 1}};
  const double x = t * 3.0;
  const int i = std::min(2, int(x));
  const float f = float(x - double(i));
  return stops[i] * (1.0f - f) + stops[i + 1] * f;
}

std::string pymol_pathline_script(const PymolPathlineScene& s, bool pml) {
  std::string out;
  out.append(
      "# Solvent pathlines written by tessera mol pathlines (thesis §3.6.2).\n"
      "# Run: pymol -cq FILE.py, or inside PyMOL: run FILE.py\n"
      "from pymol import cmd\n"
      "from pymol.cgo import COLOR, CYLINDER, SPHERE\n\n");
  {
    CgoList all(out, "pathlines");
    for (const PymolPath& p : s.paths) path_cylinders(all, p, s);
    all.close();
    load(out, "pathlines", "pathlines");
  }
  if (s.per_molecule) {
    std::map<int, std::vector<const PymolPath*>> by_resid;  // resid order: stable object names
    for (const PymolPath& p : s.paths) by_resid[p.resid].push_back(&p);
    for (const auto& [resid, paths] : by_resid) {
      std::string name = "pathline_";
      name += std::to_string(resid);
      CgoList one(out, "m");
      for (const PymolPath* p : paths) path_cylinders(one, *p, s);
      one.close();
      load(out, "m", name);
    }
    if (!by_resid.empty()) out.append("cmd.group(\"pathline_molecules\", \"pathline_*\")\ncmd.disable(\"pathline_molecules\")\n");
  }
  if (s.clusters) {
    CgoList cl(out, "clusters");
    for (const mol::PathCluster& c : s.clusters->clusters)
      cl.sphere(c.centre, std::max(c.radius, 0.3), c.helper ? glm::vec3(0.6f, 0.6f, 0.6f) : glm::vec3(0.1f, 0.8f, 0.2f));
    cl.close();
    load(out, "clusters", "clusters");
    std::size_t w_max = 1;
    for (const mol::PathEdge& e : s.clusters->edges) w_max = std::max(w_max, e.weight);
    CgoList ed(out, "edges");
    const int n = std::max(1, s.edge_samples);
    const glm::vec3 yellow(1, 1, 0), blue(0, 0, 1);
    for (const mol::PathEdge& e : s.clusters->edges) {
      // Radius from 1× to 4× edge_radius by sqrt of the weight share (a tube's area ~ its count).
      const double r = s.edge_radius * (1.0 + 3.0 * std::sqrt(double(e.weight - 1) / double(std::max<std::size_t>(w_max - 1, 1))));
      for (int k = 0; k < n; ++k) {
        const double t0 = double(k) / n, t1 = double(k + 1) / n;
        ed.cylinder(mol::bezier_point(e.bezier, t0), mol::bezier_point(e.bezier, t1), r, yellow * float(1 - t0) + blue * float(t0),
                    yellow * float(1 - t1) + blue * float(t1));
      }
    }
    ed.close();
    load(out, "edges", "edges");
  }
  if (s.openings) {
    CgoList op(out, "openings");
    for (const mol::PathOpening& o : s.openings->openings)
      op.sphere(o.centre, 0.4 + 0.2 * std::sqrt(double(o.point_count)), glm::vec3(0.9f, 0.1f, 0.9f));
    op.close();
    load(out, "openings", "openings");
  }
  if (!pml) return out;
  std::string wrapped = "python\n";
  wrapped.append(out).append("python end\n");
  return wrapped;
}

void write_pymol_pathlines(const std::filesystem::path& path, const PymolPathlineScene& scene) {
  write_file_atomic(path, pymol_pathline_script(scene, path.extension() == ".pml"));
}

}  // namespace tessera::io
