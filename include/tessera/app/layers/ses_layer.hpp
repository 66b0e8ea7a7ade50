#pragma once
// The solvent excluded surface of a selection (mol::build_reduced_surface + mol::build_ses,
// thesis §3.3.3), ray cast exactly: atom spheres for the convex patches, tori for the saddles,
// concave spherical triangles cut by their neighbouring probes. It follows the trajectory: on a
// new frame the reduced surface is updated piecewise (mol::update_reduced_surface, with the
// representation's motion threshold), on a new selection or probe built again. A new colour only
// recolours. docs/ses.md.
#include <optional>
#include <string>
#include <vector>

#include "tessera/app/layer.hpp"
#include "tessera/app/ses_representation.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/surface/reduced_surface.hpp"
#include "tessera/mol/surface/ses.hpp"

namespace tessera::app {

class MoleculeDocument;

/// What the last surface build measured, for the panel and tests.
struct SesStats {
  std::size_t atoms = 0;
  double area = 0, volume = 0, outer_area = 0, outer_volume = 0;  // Å², Å³
  int components = 0, cavities = 0;
  std::size_t convex = 0, tori = 0, concave = 0;
  int singular = 0;
  std::size_t surface_builds = 0, piecewise_updates = 0, rebuilds = 0;
  int moved_atoms = 0;      // the last update
  double build_ms = 0;      // the last RS + SES, wall clock
  std::size_t gpu_bytes = 0;  // per-instance data of the batches
  Status status;
};

/// Bytes of per-instance data the layer sends to the GPU for `ses` (spheres of the convex atoms,
/// tori, spherical triangles and their cutting probes), outer components only unless cavities.
std::size_t ses_gpu_bytes(const mol::SesResult& ses, bool cavities);

class SesLayer final : public Layer {
 public:
  explicit SesLayer(MoleculeDocument& doc);
  std::string label() const override;
  /// The keys of ses_representation_fields and mol::reduced_surface_fields, flat in one entry.
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  SesRepresentation& representation() { return rep_; }
  const SesRepresentation& representation() const { return rep_; }
  mol::ReducedSurfaceParams& params() { return params_; }
  const mol::ReducedSurfaceParams& params() const { return params_; }

  const SesStats& stats() const { return stats_; }
  /// The surface as drawn now (after the last build).
  const mol::ReducedSurface& reduced_surface() const { return rs_; }
  const mol::SesResult& ses() const { return ses_; }
  /// The atoms the surface is built on (the selection), in the reduced surface's order.
  const std::vector<std::uint32_t>& atoms() const;

 protected:
  std::uint64_t source_revision() const override;
  void build(LayerBatches& out) override;

 private:
  void update_surface();
  MoleculeDocument& doc_;
  SesRepresentation rep_;
  mol::ReducedSurfaceParams params_;
  mol::ReducedSurface rs_;
  mol::SesResult ses_;
  std::vector<std::uint32_t> surface_atoms_;   // of rs_
  std::uint64_t surface_positions_ = ~0ull;    // positions revision rs_ was built or updated on
  std::string surface_settings_;               // selection + probe rs_ was built with
  SesStats stats_;
};

}  // namespace tessera::app
