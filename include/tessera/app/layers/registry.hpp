#pragma once
// Every layer type by its session name. Adding a layer: its own file pair under layers/ and one
// row in src/app/layers/registry.cpp (docs/architecture.md, "How to add a layer").
#include <memory>
#include <string>
#include <vector>

#include "tessera/app/layer.hpp"

namespace tessera::app {

class MeshDocument;
class MoleculeDocument;
class DtiDocument;

struct LayerTypeInfo {
  const char* type;   // session name
  const char* label;  // for the "add layer" menu
};

/// The types a document of this kind can hold, in menu order.
const std::vector<LayerTypeInfo>& mesh_layer_types();
const std::vector<LayerTypeInfo>& molecule_layer_types();
const std::vector<LayerTypeInfo>& dti_layer_types();

/// A new layer with default settings. Throws Error(invalid_input) naming an unknown type.
std::unique_ptr<Layer> make_mesh_layer(const std::string& type, MeshDocument& doc);
std::unique_ptr<Layer> make_molecule_layer(const std::string& type, MoleculeDocument& doc);
std::unique_ptr<Layer> make_dti_layer(const std::string& type, DtiDocument& doc);

}  // namespace tessera::app
