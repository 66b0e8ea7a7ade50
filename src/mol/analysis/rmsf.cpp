#include "tessera/mol/analysis/rmsf.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tessera/mol/analysis/align.hpp"

namespace tessera::mol {

RmsfResult rmsf(TrajectoryReader& reader, const RmsfParams& params, Progress& progress) {
  RmsfResult result;
  const std::size_t natoms = reader.atom_count();
  result.atoms = params.atoms;
  if (result.atoms.empty()) {
    result.atoms.resize(natoms);
    std::iota(result.atoms.begin(), result.atoms.end(), 0u);
  }
  const std::vector<std::uint32_t>* lists[2] = {&result.atoms, &params.fit_selection};
  for (const auto* list : lists)
    for (std::uint32_t i : *list)
      if (i >= natoms) {
        result.status = Status::error(StatusCode::invalid_input, "atom index " + std::to_string(i) + " out of range");
        return result;
      }
  const std::size_t n = reader.frame_count();
  const std::size_t first = params.first_frame, last = params.last_frame == 0 ? n : std::min(params.last_frame, n);
  if (first >= last) {
    result.status = Status::error(StatusCode::invalid_input, "empty frame range");
    return result;
  }
  const bool fit = !params.fit_selection.empty();
  if (fit && params.reference_frame >= reader.frame_count()) {
    result.status = Status::error(StatusCode::invalid_input, "reference frame out of range");
    return result;
  }
  const std::size_t m = result.atoms.size();
  std::vector<glm::dvec3> mean(m, glm::dvec3(0)), m2(m, glm::dvec3(0));  // Welford accumulators
  try {
    Frame ref, f;
    if (fit) reader.read_frame(params.reference_frame, ref);
    const long long passes = fit && params.fit_to_average ? 2 : 1;
    if (passes == 2) {
      // Pass 1: mean of the fitted selection over the frame range becomes the fit target.
      std::vector<glm::dvec3> sum(natoms, glm::dvec3(0));
      for (std::size_t i = first; i < last; ++i) {
        progress.check();
        reader.read_frame(i, f);
        RigidTransform t = kabsch_fit(f.positions, ref.positions, params.fit_selection).transform;
        for (std::uint32_t a : params.fit_selection) sum[a] += glm::dvec3(t.apply(f.positions[a]));
        progress.report((long long)(i - first + 1), passes * (long long)(last - first));
      }
      for (std::uint32_t a : params.fit_selection) ref.positions[a] = glm::vec3(sum[a] / double(last - first));
    }
    std::size_t k = 0;
    for (std::size_t i = first; i < last; ++i) {
      progress.check();
      reader.read_frame(i, f);
      RigidTransform t;
      if (fit) t = kabsch_fit(f.positions, ref.positions, params.fit_selection).transform;
      ++k;
      for (std::size_t a = 0; a < m; ++a) {
        glm::dvec3 p = fit ? glm::dvec3(t.apply(f.positions[result.atoms[a]])) : glm::dvec3(f.positions[result.atoms[a]]);
        glm::dvec3 d = p - mean[a];
        mean[a] += d / double(k);
        m2[a] += d * (p - mean[a]);
      }
      progress.report((passes - 1) * (long long)(last - first) + (long long)(i - first + 1),
                      passes * (long long)(last - first));
    }
    result.frames = k;
    result.rmsf_angstrom.resize(m);
    for (std::size_t a = 0; a < m; ++a)
      result.rmsf_angstrom[a] = std::sqrt((m2[a].x + m2[a].y + m2[a].z) / double(k));
    result.status = reader.status();
  } catch (const Cancelled&) {
    result.status = Status::cancelled();
  } catch (const Error& e) {
    result.status = Status::error(e.code(), e.what());
  }
  return result;
}

double rmsf_to_b_factor(double r) { return 8.0 * M_PI * M_PI / 3.0 * r * r; }

std::vector<Rgba> rmsf_colors(std::span<const double> rmsf, double max_angstrom) {
  double hi = max_angstrom > 0 ? max_angstrom : 0.0;
  if (hi <= 0)
    for (double v : rmsf) hi = std::max(hi, v);
  std::vector<Rgba> out(rmsf.size());
  for (std::size_t i = 0; i < rmsf.size(); ++i) {
    float t = hi > 0 ? float(std::clamp(rmsf[i] / hi, 0.0, 1.0)) : 0.0f;
    out[i] = t < 0.5f ? pack_rgbaf(2 * t, 2 * t, 1.0f) : pack_rgbaf(1.0f, 2 - 2 * t, 2 - 2 * t);
  }
  return out;
}

}  // namespace tessera::mol
