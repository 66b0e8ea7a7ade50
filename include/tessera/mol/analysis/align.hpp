#pragma once
// Protein alignment (thesis §3.3.3, Kabsch [Kab76, Kab78]): the rotation and translation that
// minimise the RMSD between a selection of a frame and the same atoms of a reference, applied on
// the fly per frame so the trajectory file stays untouched.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/traj/frame.hpp"

namespace tessera::mol {

/// p' = rotation * (p - from_center) + to_center.
struct RigidTransform {
  glm::dmat3 rotation{1.0};
  glm::dvec3 from_center{0.0}, to_center{0.0};  // Å
  glm::vec3 apply(const glm::vec3& p) const;
};

struct KabschInput {
  std::span<const glm::vec3> mobile;     // Å, moved onto the reference
  std::span<const glm::vec3> reference;  // Å, the same atoms in the same order
};

struct KabschParams {
  std::span<const std::uint32_t> selection;  // atoms fitted (empty: every atom)
};

struct KabschResult {
  RigidTransform transform;  // moves mobile onto reference
  double rmsd = 0;           // Å, over the selection after the fit (unweighted)
  Status status;             // invalid_input when the arrays differ in size, are empty or an index is out of range
};

/// Unweighted least-squares superposition of mobile[sel] onto reference[sel] (centres of
/// geometry, proper rotation only).
KabschResult kabsch_fit(const KabschInput& input, const KabschParams& params = {}, Progress& progress = Progress::none());

/// kabsch_fit of two frames inside a computation that reports through capture_status: a failed
/// fit throws its Status.
KabschResult fit_frames(const Frame& mobile, const Frame& reference, std::span<const std::uint32_t> selection);

/// RMSD without any fitting, over the selection (empty: all), Å.
double rmsd_no_fit(std::span<const glm::vec3> a, std::span<const glm::vec3> b, std::span<const std::uint32_t> selection);

void apply_transform(const RigidTransform& t, std::span<glm::vec3> positions);

/// A FrameSource transform: fits every frame to a fixed reference on a selection.
class FrameAligner {
 public:
  FrameAligner(std::vector<glm::vec3> reference, std::vector<std::uint32_t> selection)
      : reference_(std::move(reference)), selection_(std::move(selection)) {}
  /// Aligns the whole frame by the fit of its selection; returns the RMSD after the fit (Å).
  double operator()(Frame& frame) const;

 private:
  std::vector<glm::vec3> reference_;
  std::vector<std::uint32_t> selection_;
};

}  // namespace tessera::mol
