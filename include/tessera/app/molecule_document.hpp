#pragma once
// A structure with several atom representations, each on its own selection and colour scheme.
#include <memory>
#include <string>
#include <vector>

#include "tessera/app/atom_representation.hpp"
#include "tessera/app/document.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/mol/structure/color_scheme.hpp"
#include "tessera/mol/traj/frame.hpp"
#include "tessera/mol/structure/molecule.hpp"

namespace tessera::mol {
class FrameSource;
}

namespace tessera::app {

class MoleculeDocument final : public Document {
 public:
  explicit MoleculeDocument(std::shared_ptr<mol::Molecule> molecule);
  const char* kind() const override { return "molecule"; }
  Bounds bounds() const override;
  void draw(const render::Renderer& renderer, const render::FrameView& frame) override;
  void release_gpu() override;
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  std::string summary() const override;

  const mol::Molecule& molecule() const { return *molecule_; }
  std::vector<AtomRepresentation>& representations() { return reps_; }
  void mark_dirty() { dirty_ = true; }
  /// Atoms each representation draws (selection evaluated on the current frame); throws
  /// ParseError for bad selections.
  std::vector<std::uint32_t> selected_atoms(const AtomRepresentation& rep) const;

  // ---- trajectory (streamed, out of core; docs/trajectory.md) ----
  /// Attaches a trajectory; throws when unreadable or its atom count differs from the structure.
  void attach_trajectory(const std::filesystem::path& path);
  bool has_trajectory() const { return source_ != nullptr; }
  const std::filesystem::path& trajectory_path() const { return trajectory_path_; }
  std::size_t frame_count() const;
  std::size_t frame() const { return frame_; }
  double frame_time_ps() const { return current_ ? current_->time_ps : 0.0; }
  /// Shows frame i (clamped); direction tells the prefetcher where playback goes.
  void set_frame(std::size_t i, int direction = +1);
  /// Positions drawn now: the current frame's, or the structure's when no trajectory.
  std::span<const glm::vec3> positions() const;
  /// Frame i blended linearly towards frame i+1 by t in [0,1) (smooth playback).
  void set_frame_interpolated(std::size_t i, float t);
  /// Fit every frame to the first on a selection (empty: off), applied on the fly for display.
  void set_alignment(const std::string& selection);
  const std::string& alignment() const { return align_selection_; }
  /// Periodic make-whole of residues split across the box, applied on the fly for display.
  void set_make_whole(bool on);
  bool make_whole() const { return make_whole_; }

  /// Per-atom values for the "per_atom" colour scheme (e.g. RMSF in Å); empty clears them.
  void set_per_atom_values(std::vector<float> values, std::string label);
  const std::vector<float>& per_atom_values() const { return per_atom_; }
  const std::string& per_atom_label() const { return per_atom_label_; }
  /// RMSF of every atom over the whole trajectory (fit on `fit_selection`, empty: none), stored
  /// as the per-atom values. Streams the trajectory once more; progress and cancel honoured.
  void compute_rmsf(const std::string& fit_selection, Progress& progress);
  /// The same values without touching the document (safe on a job thread); apply them with
  /// apply_rmsf on the UI thread.
  std::vector<float> rmsf_values(const std::string& fit_selection, Progress& progress) const;
  void apply_rmsf(std::vector<float> values, const std::string& fit_selection);

 private:
  void rebuild();
  std::shared_ptr<mol::Molecule> molecule_;
  std::vector<AtomRepresentation> reps_{AtomRepresentation{}};
  bool dirty_ = true;
  struct RepGpu {
    std::unique_ptr<render::GpuSpheres> spheres;
    std::unique_ptr<render::GpuCylinders> bonds;
    std::unique_ptr<render::GpuLines> lines;
  };
  std::vector<RepGpu> gpu_;  // one per representation
  std::filesystem::path trajectory_path_;
  std::shared_ptr<mol::FrameSource> source_;
  std::shared_ptr<const mol::Frame> current_;
  std::size_t frame_ = 0;
  std::string align_selection_;
  bool make_whole_ = false;
  std::vector<float> per_atom_;
  std::string per_atom_label_;
  std::string rmsf_fit_;   // set when the session asked for RMSF colouring
  bool rmsf_requested_ = false;
  void update_transform();
};

}  // namespace tessera::app
