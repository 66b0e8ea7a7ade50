#pragma once
// One atom representation (spacefill, SAS, stick, ball-and-stick, lines) on its own selection and
// colour scheme. Its atoms come from the document's selection cache, so a selection is parsed and
// evaluated once, again per frame only when it depends on positions.
#include <string>

#include "tessera/app/layer.hpp"
#include "tessera/mol/structure/color_scheme.hpp"

namespace tessera::app {

class MoleculeDocument;

enum class AtomStyle { spacefill, sas, stick, ball_and_stick, lines };
inline constexpr AtomStyle all_atom_styles[] = {AtomStyle::spacefill, AtomStyle::sas, AtomStyle::stick, AtomStyle::ball_and_stick,
                                                AtomStyle::lines};
const char* to_string(AtomStyle s);

struct AtomRepresentation {
  AtomStyle style = AtomStyle::spacefill;
  std::string selection = "all";               // selection language (docs/selection.md)
  mol::ColorScheme color = mol::ColorScheme::element;
  Rgba uniform_color = pack_rgba(200, 200, 200);
  float radius_scale = 1.0f;                   // times the van der Waals radius
  float probe_radius = 1.4f;                   // Å, SAS spheres: radius + probe
  float bond_radius = 0.2f;                    // Å, stick and ball-and-stick bonds
  float ball_scale = 0.25f;                    // ball-and-stick: ball radius = ball_scale * vdW
};

class AtomLayer final : public Layer {
 public:
  AtomLayer(MoleculeDocument& doc, AtomStyle style);
  std::string type() const override { return to_string(rep_.style); }
  std::string label() const override;
  /// {"type", "selection", "color", "uniform_color", "radius_scale", "probe_radius", "bond_radius",
  /// "ball_scale", "visible"}; a bad selection throws ParseError.
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  AtomRepresentation& representation() { return rep_; }
  const AtomRepresentation& representation() const { return rep_; }
  /// The atoms drawn (cached by the document). Throws ParseError for a bad selection.
  const std::vector<std::uint32_t>& atoms() const;

 protected:
  std::uint64_t source_revision() const override;
  void build(LayerBatches& out) override;

 private:
  MoleculeDocument& doc_;
  AtomRepresentation rep_;
};

}  // namespace tessera::app
