#pragma once
// A structure and its layers (atom representations, cartoon, SES, haptics, pathlines), with
// an optional trajectory played by a TrajectoryPlayer. Selections are compiled and evaluated once
// per text, again per frame only when they depend on positions.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tessera/app/cached.hpp"
#include "tessera/app/document.hpp"
#include "tessera/app/layer.hpp"
#include "tessera/app/layers/atom_layer.hpp"
#include "tessera/app/trajectory_player.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/mol/structure/molecule.hpp"

namespace tessera::mol {
class Selection;
}

namespace tessera::app {

class MoleculeDocument final : public Document {
 public:
  /// With one spacefill layer on all atoms.
  explicit MoleculeDocument(std::shared_ptr<mol::Molecule> molecule);
  ~MoleculeDocument() override;
  const char* kind() const override { return "molecule"; }
  /// Of the atoms the visible layers draw (fit ignores hidden water).
  Bounds bounds() const override;
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  std::string summary() const override;

  const mol::Molecule& molecule() const { return *molecule_; }
  /// The structure shared with a job that outlives this call (pathline extraction).
  std::shared_ptr<const mol::Molecule> shared_molecule() const { return molecule_; }
  LayerStack& layers() override { return layers_; }
  const LayerStack& layers() const { return layers_; }
  std::vector<AtomLayer*> atom_layers() const { return layers_.all_of<AtomLayer>(); }

  /// Sorted atom indices of a selection on the positions shown now, cached by text (and by frame
  /// when it depends on positions). Throws ParseError for a bad selection.
  const std::vector<std::uint32_t>& require_selection(const std::string& text) const;
  std::size_t selection_evaluations() const { return selection_evaluations_; }  // (tests)

  // ---- trajectory (streamed, out of core; docs/trajectory.md) ----
  /// Attaches a trajectory; throws when unreadable or its atom count differs from the structure.
  void attach_trajectory(const std::filesystem::path& path);
  void attach_trajectory(const std::filesystem::path& path, std::unique_ptr<mol::TrajectoryReader> reader);
  bool has_trajectory() const { return player_ != nullptr; }
  TrajectoryPlayer* player() { return player_.get(); }
  const TrajectoryPlayer* player() const { return player_.get(); }
  /// Positions drawn now: the player's frame, or the structure's when no trajectory.
  std::span<const glm::vec3> positions() const;

  /// Moves when the drawn positions or per-atom values change; layers key their batches on it.
  std::uint64_t revision() const;
  /// Model-space origin of the render batches.
  glm::dvec3 origin() const;

  /// Per-atom values for the "per_atom" colour scheme (e.g. RMSF in Å); empty clears them.
  void set_per_atom_values(std::vector<float> values, std::string label);
  const std::vector<float>& per_atom_values() const { return per_atom_; }
  const std::string& per_atom_label() const { return per_atom_label_; }
  /// RMSF of every atom over the whole trajectory (fit on `fit_selection`, empty: none), on a
  /// reader of its own (safe on a job thread); apply the values with apply_rmsf on the UI thread.
  std::vector<float> rmsf_values(const std::string& fit_selection, Progress& progress) const;
  void apply_rmsf(std::vector<float> values, const std::string& fit_selection);

 private:
  struct SelectionEntry {
    std::shared_ptr<const mol::Selection> compiled;  // null: all atoms
    std::uint64_t positions_revision = ~0ull;        // of the positions it was evaluated on
    std::vector<std::uint32_t> atoms;
  };
  std::shared_ptr<mol::Molecule> molecule_;
  LayerStack layers_;
  std::unique_ptr<TrajectoryPlayer> player_;
  std::vector<float> per_atom_;
  std::string per_atom_label_;
  std::uint64_t values_revision_ = 0;
  std::string rmsf_fit_;   // set when the session asked for RMSF colouring
  bool rmsf_requested_ = false;
  mutable std::map<std::string, SelectionEntry> selections_;
  mutable std::size_t selection_evaluations_ = 0;
  mutable Cached<Bounds, std::pair<std::uint64_t, std::uint64_t>> bounds_;
};

}  // namespace tessera::app
