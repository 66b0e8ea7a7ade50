#pragma once
// A DTI document's entries in the workspace tree (private to the GUI): tracking (seeds,
// parameters, Track as a job with progress and Cancel, the statistics of the last run), the FA
// slice and the fibres, each with its settings.
#include <cstddef>

#include "tessera/app/panels.hpp"

namespace tessera::app {

class DtiDocument;

void draw_dti_tree(Workbench& wb, GuiState& gui, DtiDocument& doc, std::size_t doc_index);

}  // namespace tessera::app
