#pragma once
// A molecule's entries in the workspace tree (private to the GUI): its representations, each
// atom layer or the cartoon, in drawing order, with "+ representation" and "+ cartoon".
#include <string>

#include "tessera/app/panels.hpp"

namespace tessera::app {

class MoleculeDocument;
class CartoonLayer;

void draw_molecule_tree(GuiState& gui, MoleculeDocument& doc, std::size_t doc_index);
/// The cartoon layer's settings under its open tree node (`key` names its items) and what the
/// last build made; edits touch the layer, which rebuilds on the next draw.
void draw_cartoon_settings(GuiState& gui, CartoonLayer& layer, const std::string& key);

}  // namespace tessera::app
