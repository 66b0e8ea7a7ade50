#include "mol_frames.hpp"

namespace tessera::cli {

std::string skipped_warning(const io::FrameCheckResult& check) {
  std::string w;
  if (!check.bad_frames.empty())
    w = "skipped " + std::to_string(check.bad_frames.size()) + " damaged frame(s) of " +
        std::to_string(check.indexed_count) + " (" + io::describe_frames(check.bad_frames) +
        "), the first: " + check.bad_messages.front();
  if (check.scan_damage.damaged) {
    if (!w.empty()) w += "; ";
    w += "frames from " + std::to_string(check.scan_damage.first_bad_frame) +
         " on are not readable: " + check.scan_damage.message;
  }
  return w;
}

mol::Molecule read_topology(const std::string& path, io::StructureReadParams params, bool drop_nonfinite) {
  params.drop_nonfinite = drop_nonfinite;
  io::StructureReadResult r = io::read_structure_checked(path, params);
  if (r.dropped_nonfinite_count)
    std::fprintf(stderr, "tessera: warning: left out %zu atom(s) with a non-finite coordinate, the first %s\n",
                 r.dropped_nonfinite_count, r.first_dropped.c_str());
  return std::move(r.molecule);
}

}  // namespace tessera::cli
