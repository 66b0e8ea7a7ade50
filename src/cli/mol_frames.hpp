#pragma once
// How the mol subcommands meet a damaged trajectory (docs/trajectory.md, "Damaged files"): by
// default an error naming the frame and the byte offset, exit 1, nothing on stdout; with
// --skip-bad-frames the analysis runs on the readable frames and a warning says how many were
// left out and which.
#include <cstddef>
#include <cstdio>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "tessera/core/status.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/io/traj/frame_check.hpp"
#include "tessera/mol/traj/trajectory.hpp"

namespace tessera::cli {

inline constexpr const char* kSkipHint = " (--skip-bad-frames analyses the readable frames)";

/// The frames an analysis ran on: file frame number of each frame it saw, and what was left out.
struct UsedFrames {
  std::vector<std::size_t> file_frames;  // empty: every frame, numbered as in the file
  std::vector<std::size_t> skipped;      // frames of the index that failed to decode
  std::string damage;                    // the first damage message, empty when the file is intact
  std::size_t file_frame(std::size_t i) const { return file_frames.empty() ? i : file_frames[i]; }
};

/// The warning line for frames left out, or "" when none were.
std::string skipped_warning(const io::FrameCheckResult& check);

/// Runs run(reader, reference_frame) under the policy above. Throws Error(parse_error) with the
/// located message when the file is damaged and !skip; otherwise returns run's result (whose
/// status the caller reports) and fills `used`. `reference` is a file frame number.
template <class Run>
auto analyse_frames(std::unique_ptr<mol::TrajectoryReader>& reader, bool skip, std::size_t reference,
                    UsedFrames& used, Run run) -> decltype(run(*reader, reference)) {
  const mol::TrajectoryDamage scan = reader->damage();
  if (scan.damaged && !skip) throw Error(StatusCode::parse_error, scan.message + kSkipHint);
  if (!scan.damaged) {
    auto r = run(*reader, reference);
    if (r.status.code != StatusCode::parse_error) return r;
    if (!skip) throw Error(StatusCode::parse_error, r.status.message + kSkipHint);
  }
  const io::FrameCheckResult check = io::check_frames(*reader);
  used.skipped = check.bad_frames;
  used.damage = check.first_damage();
  used.file_frames = check.readable_frames();
  if (used.file_frames.empty()) throw Error(StatusCode::parse_error, "no readable frame: " + used.damage);
  std::size_t ref = used.file_frames.size();
  for (std::size_t k = 0; k < used.file_frames.size(); ++k)
    if (used.file_frames[k] == reference) ref = k;
  for (std::size_t b = 0; b < check.bad_frames.size(); ++b)
    if (check.bad_frames[b] == reference)
      throw Error(StatusCode::invalid_input, "reference frame " + std::to_string(reference) + " is damaged: " +
                                                 check.bad_messages[b]);
  if (ref == used.file_frames.size()) ref = reference + used.file_frames.size();  // beyond: the analysis says so
  const std::string warning = skipped_warning(check);
  if (!warning.empty()) std::fprintf(stderr, "tessera: warning: %s\n", warning.c_str());
  reader = io::keep_frames(std::move(reader), used.file_frames);
  return run(*reader, ref);
}

/// Runs a subcommand body so that no C++ library text reaches the user: an allocation or container
/// failure that escaped the readers' own checks becomes an Error naming the input.
template <class Body>
void run_guarded(const std::string& input, Body body) {
  try {
    body();
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw Error(StatusCode::internal, input + ": not enough memory to process the input");
  } catch (const std::length_error&) {
    throw Error(StatusCode::internal, input + ": a size in the input is beyond what can be held");
  } catch (const std::out_of_range&) {
    throw Error(StatusCode::internal, input + ": an index in the input is out of range");
  }
}

/// Reads a topology with the non-finite policy: an error naming the atom, or with `drop` the
/// atoms left out and a warning saying how many.
mol::Molecule read_topology(const std::string& path, io::StructureReadParams params, bool drop_nonfinite);

}  // namespace tessera::cli
