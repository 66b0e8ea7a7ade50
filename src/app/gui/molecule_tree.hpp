#pragma once
// A molecule's entries in the workspace tree (private to the GUI): its representations, each
// atom layer, the cartoon, the SES, haptics or pathlines, in drawing order, with "+ representation", "+ cartoon",
// "+ SES", "+ haptics", "+ pathlines".
#include <string>

#include "tessera/app/panels.hpp"

namespace tessera::app {

class MoleculeDocument;
class CartoonLayer;
class SesLayer;
class HapticsLayer;
class PathlinesLayer;
class SolventFilterLayer;

void draw_molecule_tree(GuiState& gui, MoleculeDocument& doc, std::size_t doc_index);
/// The cartoon layer's settings under its open tree node (`key` names its items) and what the
/// last build made; edits touch the layer, which rebuilds on the next draw.
void draw_cartoon_settings(GuiState& gui, CartoonLayer& layer, const std::string& key);
/// The SES layer's settings and what its last surface build measured.
void draw_ses_settings(GuiState& gui, MoleculeDocument& doc, SesLayer& layer, const std::string& key);
/// The haptics layer: device, Start/Stop, mode and parameters, what the servo measures, live plots.
/// The solvent filter layer: criteria, colouring, the passing count and a histogram of the value.
void draw_solvent_filter_settings(GuiState& gui, MoleculeDocument& doc, SolventFilterLayer& layer, const std::string& key);
void draw_haptics_settings(GuiState& gui, MoleculeDocument& doc, HapticsLayer& layer, const std::string& key);
/// The pathlines layer: ROI, extraction (a job), mode, smoothing and clustering, encodings, statistics.
void draw_pathlines_settings(GuiState& gui, MoleculeDocument& doc, PathlinesLayer& layer, const std::string& key);

}  // namespace tessera::app
