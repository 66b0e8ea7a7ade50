#pragma once
// File actions shared by the panels (the Workspace tree's Save and the file browser's Save as).
#include <filesystem>

#include "tessera/app/panels.hpp"

namespace tessera::app {

class MeshDocument;

/// Writes the document to `target` (its deck's format keeps untouched cards); the log and the
/// status bar say what was written, or why not.
void save_mesh(Workbench& wb, GuiState& gui, MeshDocument& d, const std::filesystem::path& target);

}  // namespace tessera::app
