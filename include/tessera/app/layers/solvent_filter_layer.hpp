#pragma once
// The solvent filter layer (thesis §3.6.1, docs/solvent_filters.md): the solvent molecules that
// pass the filter, drawn as spheres and coloured by the filtered value. On a trajectory the filter
// runs again on every frame drawn (3–4 ms on TEM-1's 8,519 waters), so the picture follows the
// player; the speed criterion needs consecutive frames (a jump leaves the speed unknown for that
// frame, and such molecules fail it).
#include <memory>
#include <string>

#include "tessera/app/layer.hpp"
#include "tessera/app/solvent_filter_representation.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/solvent/filters.hpp"

namespace tessera::app {

class MoleculeDocument;

/// What the panel shows; refreshed by each build.
struct SolventFilterStats {
  Status status;                       // the filter's or the settings' error, shown in red
  std::size_t solvent_molecules = 0;   // candidates (water, ions when included)
  std::size_t passed = 0;
  std::size_t frame = 0;               // trajectory frame evaluated
  double value_lo = 0.0, value_hi = 0.0;  // range of the colour value over the passing molecules
  mol::FilterCriterion value_criterion = mol::FilterCriterion::none;
  double evaluate_ms = 0.0;            // the last evaluation
  std::size_t evaluations = 0;         // since the layer was made (tests: one per frame drawn)
};

class SolventFilterLayer final : public Layer {
 public:
  explicit SolventFilterLayer(MoleculeDocument& doc);
  ~SolventFilterLayer() override;
  std::string label() const override;
  nlohmann::json settings() const override;
  /// Validates the keys and the selection; a bad criterion setting (an empty interval, charge
  /// without charges) is not an error here: the panel shows it in red and nothing is drawn.
  void apply_settings(const nlohmann::json& s) override;
  SolventFilterRepresentation& representation() { return rep_; }
  const SolventFilterRepresentation& representation() const { return rep_; }
  const SolventFilterStats& stats() const { return stats_; }
  /// The last evaluation (per solvent molecule), for tests and the panel.
  const mol::SolventFilterResult& result() const { return result_; }

 protected:
  std::uint64_t source_revision() const override;
  void build(LayerBatches& out) override;

 private:
  void evaluate();
  MoleculeDocument& doc_;
  SolventFilterRepresentation rep_;
  std::unique_ptr<mol::SolventFilter> filter_;  // rebuilt when the settings change
  std::uint64_t filter_settings_ = ~0ull;       // settings revision it was built for
  mol::SolventFilterResult result_;
  mol::Box box_;                                // the cell of the frame evaluated
  SolventFilterStats stats_;
};

}  // namespace tessera::app
