#include "tessera/mol/analysis/rmsd.hpp"

#include "tessera/mol/analysis/align.hpp"

namespace tessera::mol {

RmsdResult rmsd_over_time(TrajectoryReader& reader, const RmsdParams& params, Progress& progress) {
  RmsdResult result;
  const std::size_t n = reader.frame_count();
  if (params.reference_frame >= n) {
    result.status = Status::error(StatusCode::invalid_input, "reference frame " + std::to_string(params.reference_frame) +
                                                                 " beyond the " + std::to_string(n) + " frames");
    return result;
  }
  for (std::uint32_t i : params.selection)
    if (i >= reader.atom_count()) {
      result.status = Status::error(StatusCode::invalid_input, "selection index " + std::to_string(i) + " out of range");
      return result;
    }
  result.atom_count = params.selection.empty() ? reader.atom_count() : params.selection.size();
  result.status = capture_status([&] {
    Frame ref, f;
    reader.read_frame(params.reference_frame, ref);
    result.rmsd_angstrom.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      progress.check();
      reader.read_frame(i, f);
      result.rmsd_angstrom.push_back(params.superimpose ? fit_frames(f, ref, params.selection).rmsd
                                                        : rmsd_no_fit(f.positions, ref.positions, params.selection));
      result.time_ps.push_back(f.time_ps);
      progress.report((long long)i + 1, (long long)n);
    }
    return reader.status();
  });
  return result;
}

}  // namespace tessera::mol
