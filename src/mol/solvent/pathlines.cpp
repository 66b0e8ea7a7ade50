#include "tessera/mol/solvent/pathlines.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace tessera::mol {
namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

struct Track {
  bool in_visit = false;        // inside the ROI at the last frame
  bool extending = false;       // after exit, still recording the after-extension
  std::size_t after_frames = 0; // frames recorded after exit
  double after_length = 0.0;    // Å recorded after exit
  std::size_t previous_last = kNone;  // last inside frame of the previous visit
  Pathline path;
};

double polyline_length(const std::vector<glm::vec3>& p) {
  double s = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) s += glm::length(glm::dvec3(p[i]) - glm::dvec3(p[i - 1]));
  return s;
}

// Is the geometric ROI's bounding box clear of the cell's bounding box (frame 0)?
bool outside_cell(const Roi& roi, const Box& cell) {
  glm::dvec3 lo, hi;
  if (!cell.present || !roi.bounds(lo, hi)) return false;
  const glm::dmat3 m(cell.matrix());
  glm::dvec3 clo(std::numeric_limits<double>::max()), chi(-std::numeric_limits<double>::max());
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 corner = double(c & 1) * m[0] + double((c >> 1) & 1) * m[1] + double((c >> 2) & 1) * m[2];
    clo = glm::min(clo, corner), chi = glm::max(chi, corner);
  }
  for (int k = 0; k < 3; ++k)
    if (hi[k] < clo[k] || lo[k] > chi[k]) return true;
  return false;
}

}  // namespace

PathlineResult extract_pathlines(const Molecule& mol, TrajectoryReader& reader, const Roi& roi,
                                 const PathlineParams& params, Progress& progress) {
  PathlineResult result;
  if (params.persist == 0) {
    result.status = Status::error(StatusCode::invalid_input, "pathlines: persist must be at least 1 frame");
    return result;
  }
  if (reader.atom_count() != mol.atom_count()) {
    result.status = Status::error(StatusCode::invalid_input,
                                  "pathlines: the trajectory has " + std::to_string(reader.atom_count()) +
                                      " atoms, the structure " + std::to_string(mol.atom_count()));
    return result;
  }
  // Solvent molecules: residues with an atom in the solvent selection; tested on the first atom.
  std::vector<std::uint32_t> residue_of_mol, first_atom;
  std::vector<std::int32_t> mol_of_atom(mol.atom_count(), -1);
  result.status = capture_status([&] {
    const Selection solvent(params.solvent);
    for (std::uint32_t a : solvent.evaluate(mol)) {
      const std::uint32_t r = mol.residue[a];
      if (residue_of_mol.empty() || residue_of_mol.back() != r) {
        residue_of_mol.push_back(r);
        first_atom.push_back(mol.residues[r].first_atom);
      }
    }
  });
  if (!result.status.ok()) return result;
  const std::size_t nmol = residue_of_mol.size();
  if (nmol == 0) {
    result.status = Status::error(StatusCode::invalid_input,
                                  "pathlines: the solvent selection \"" + params.solvent + "\" matches no atoms in the structure");
    return result;
  }
  result.solvent_molecules = nmol;
  for (std::size_t m = 0; m < nmol; ++m) {
    const Residue& r = mol.residues[residue_of_mol[m]];
    for (std::uint32_t a = r.first_atom; a < r.first_atom + r.atom_count; ++a) mol_of_atom[a] = std::int32_t(m);
  }

  const std::size_t ext_limit =
      params.extend_frames > 0 ? params.extend_frames : (params.extend_angstrom > 0.0 ? params.extend_max_frames : 0);
  const double ext_length = params.extend_angstrom > 0.0 ? params.extend_angstrom : std::numeric_limits<double>::infinity();
  std::vector<glm::vec3> ring(ext_limit * nmol);  // ring[(frame % ext_limit) * nmol + m]: unwrapped first atom
  std::vector<glm::dvec3> raw(nmol), unwrapped(nmol);
  std::vector<std::uint8_t> inside(roi.geometric() ? 0 : nmol, 0);  // selection ROI: per frame
  const bool unwrap_all = ext_limit > 0;
  std::vector<Track> tracks;                          // molecules that entered at least once
  std::vector<std::uint32_t> track_mol;               // their molecule indices
  std::vector<std::int32_t> track_of(nmol, -1);       // molecule -> index into tracks
  std::map<std::uint32_t, SolventPath> kept;          // by solvent molecule index

  auto finish = [&](std::uint32_t m, Track& t) {
    t.extending = false;
    t.previous_last = t.path.last_frame;
    if (t.path.frames() < params.persist) return;
    t.path.length_angstrom = polyline_length(t.path.positions);
    SolventPath& sp = kept[m];
    sp.visits.push_back(std::move(t.path));
    t.path = Pathline{};
  };

  const std::size_t n = reader.frame_count();
  std::size_t f = 0;
  double time0 = 0.0;
  Frame frame;
  const Status pass = capture_status([&]() -> Status {
    for (; f < n; ++f) {
      progress.check();
      reader.read_frame(f, frame);
      if (frame.positions.size() != mol.atom_count())
        return Status::error(StatusCode::invalid_input, "pathlines: frame " + std::to_string(f) + " has " +
                                                            std::to_string(frame.positions.size()) + " atoms, the structure " +
                                                            std::to_string(mol.atom_count()) + "; paths up to frame " +
                                                            (f == 0 ? std::string("none") : std::to_string(f - 1)));
      if (f == 0) {
        time0 = frame.time_ps;
        if (roi.geometric() && outside_cell(roi, frame.box))
          result.warnings.push_back("the ROI (" + roi.describe() + ") lies outside the periodic cell of frame 0");
      } else if (f == 1) {
        result.frame_dt_ps = frame.time_ps - time0;
      }
      const PeriodicCell cell(frame.box);
      // With an extension every molecule is unwrapped each frame (the look-back ring needs them);
      // without, only the molecules on a path are (a path's unwrapping starts where it enters).
      if (unwrap_all)
        for (std::size_t m = 0; m < nmol; ++m) {
          const glm::dvec3 p(frame.positions[first_atom[m]]);
          unwrapped[m] = f == 0 ? p : unwrapped[m] + cell.minimum_image(p - raw[m]);
          raw[m] = p;
        }
      if (!roi.geometric()) {
        std::fill(inside.begin(), inside.end(), 0);
        for (std::uint32_t a : roi.compiled()->evaluate(mol, frame.positions, frame.box.present ? &frame.box : nullptr))
          if (mol_of_atom[a] >= 0) inside[std::size_t(mol_of_atom[a])] = 1;
      }
      for (std::size_t mi = 0; mi < nmol; ++mi) {
        const auto m = std::uint32_t(mi);
        const glm::vec3& pf = frame.positions[first_atom[mi]];
        const bool in = roi.geometric() ? roi.contains(glm::dvec3(pf), cell) : inside[mi] != 0;
        if (!unwrap_all && track_of[mi] >= 0 && tracks[std::size_t(track_of[mi])].in_visit) {
          const glm::dvec3 p(pf);
          unwrapped[mi] += cell.minimum_image(p - raw[mi]);
          raw[mi] = p;
        }
        if (in) {
          if (track_of[mi] < 0) {
            track_of[mi] = std::int32_t(tracks.size());
            tracks.emplace_back();
            track_mol.push_back(m);
          }
          Track& t = tracks[std::size_t(track_of[mi])];
          if (!t.in_visit) {
            if (t.extending) finish(m, t);
            if (!unwrap_all) unwrapped[mi] = raw[mi] = glm::dvec3(pf);
            // Before-extension from the ring, not back into the previous visit, not before frame 0.
            std::vector<glm::vec3> before;
            double len = 0.0;
            glm::dvec3 last = unwrapped[mi];
            for (std::size_t k = 1; k <= ext_limit && k <= f && len < ext_length; ++k) {
              const std::size_t g = f - k;
              if (t.previous_last != kNone && g <= t.previous_last) break;
              const glm::vec3 q = ring[(g % ext_limit) * nmol + mi];
              len += glm::length(glm::dvec3(q) - last);
              last = glm::dvec3(q);
              before.push_back(q);
            }
            t.path = Pathline{};
            t.path.first_frame = f;
            t.path.path_first_frame = f - before.size();
            t.path.positions.assign(before.rbegin(), before.rend());
            t.in_visit = true;
          }
          t.path.last_frame = f;
          t.path.positions.push_back(glm::vec3(unwrapped[mi]));
        } else if (track_of[mi] >= 0) {
          Track& t = tracks[std::size_t(track_of[mi])];
          if (t.in_visit) {
            t.in_visit = false;
            t.extending = ext_limit > 0;
            t.after_frames = 0;
            t.after_length = 0.0;
            if (!t.extending) finish(m, t);
          }
          if (t.extending) {
            const glm::dvec3 prev(t.path.positions.back());
            t.path.positions.push_back(glm::vec3(unwrapped[mi]));
            t.after_length += glm::length(unwrapped[mi] - prev);
            if (++t.after_frames >= ext_limit || t.after_length >= ext_length) finish(m, t);
          }
        }
      }
      if (ext_limit > 0)
        for (std::size_t m = 0; m < nmol; ++m) ring[(f % ext_limit) * nmol + m] = glm::vec3(unwrapped[m]);
      progress.report((long long)f + 1, (long long)n);
    }
    return Status::success();
  });
  result.frames = f;
  for (std::size_t k = 0; k < tracks.size(); ++k)
    if (tracks[k].in_visit || tracks[k].extending) finish(track_mol[k], tracks[k]);

  double dt = result.frame_dt_ps, total_frames = 0.0;
  for (auto& [m, sp] : kept) {
    const Residue& r = mol.residues[residue_of_mol[m]];
    sp.residue = residue_of_mol[m];
    sp.resid = r.resid;
    sp.resname = r.name;
    for (const Pathline& p : sp.visits) {
      sp.residence_ps += double(p.frames()) * dt;
      sp.path_length_angstrom += p.length_angstrom;
      total_frames += double(p.frames());
      ++result.path_count;
      if (p.first_frame > 0) ++result.entries;
      if (p.last_frame + 1 < result.frames) ++result.exits;
    }
    result.molecules.push_back(std::move(sp));
  }
  result.molecule_count = result.molecules.size();
  result.mean_residence_ps = result.path_count ? total_frames / double(result.path_count) * dt : 0.0;

  if (!pass.ok()) {
    result.status = pass;
    if (pass.code == StatusCode::parse_error)
      result.status.message += f == 0 ? "; no frame read" : "; paths up to frame " + std::to_string(f - 1);
  } else if (!reader.status().ok()) {
    result.status = reader.status();
    result.status.message += "; paths up to frame " + std::to_string(f == 0 ? 0 : f - 1);
  }
  return result;
}

}  // namespace tessera::mol
