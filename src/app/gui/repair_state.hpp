#pragma once
// What the Repair panel's sections keep between frames (GuiState::repair). Each tool adds its own
// member; a section reads it through repair_state(gui).
#include <memory>
#include <string>

#include "tessera/app/panels.hpp"
#include "tessera/fe/unwarp/unwarp.hpp"

namespace tessera::app {

/// Where a repair tool runs.
enum class RepairScope : int { whole_model, part, selection };

struct UnwarpSectionState {
  fe::UnwarpParams params;
  RepairScope scope = RepairScope::whole_model;
  int part = 0;                                // part index when scope == part
  int job = 0;                                 // JobRunner id while it runs
  std::shared_ptr<const fe::UnwarpResult> report;  // the last run's (applied) result
  std::string message;                         // why the last run was not applied, if so
};

struct RepairState {
  UnwarpSectionState unwarp;
  // [MERGE] the relax and deviation sections add their state here.
};

RepairState& repair_state(GuiState& gui);  // created on first use

}  // namespace tessera::app
