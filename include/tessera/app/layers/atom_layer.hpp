#pragma once
// One atom representation (spacefill, SAS, stick, ball-and-stick, lines) on its own selection and
// colour scheme. Its atoms come from the document's selection cache, so a selection is parsed and
// evaluated once, again per frame only when it depends on positions.
#include <string>

#include "tessera/app/layer.hpp"
#include "tessera/app/atom_representation.hpp"

namespace tessera::app {

class MoleculeDocument;

class AtomLayer final : public Layer {
 public:
  AtomLayer(MoleculeDocument& doc, AtomStyle style);
  std::string type() const override { return to_string(rep_.style); }
  std::string label() const override;
  /// The keys of atom_representation_fields ("visible" is the layer's); a bad selection throws
  /// ParseError.
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  /// Its settings; `visible` there is read and written through the layer's visibility.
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
