#pragma once
// What the Repair panel's sections keep between frames (GuiState::repair). Each tool adds its own
// member; a section reads it through repair_state(gui).
#include <memory>
#include <string>

#include "tessera/app/mesh_document.hpp"
#include "tessera/app/panels.hpp"
#include "tessera/fe/holes/fill_holes.hpp"
#include "tessera/fe/holes/weld.hpp"
#include "tessera/fe/relax/relax.hpp"
#include "tessera/fe/relax/relax_local.hpp"
#include "tessera/fe/remesh/remesh.hpp"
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

struct RelaxSectionState {
  fe::RelaxParams params;
  fe::RelaxLocalParams local;
  int scope = int(RepairScope::whole_model);
  int job = 0;
  std::shared_ptr<fe::RelaxResult> last;  // the report of the last applied run
  std::string last_what;
};

struct FillSectionState {
  fe::WeldParams weld;
  fe::FillParams params;
  fe::FrontFillParams front;
  int job = 0;
  std::shared_ptr<const fe::FillResult> last;  // the report of the last applied fill
};

struct RemeshSectionState {
  fe::VolumeParams volume;
  fe::RemeshParams params;
  int job = 0;
  std::shared_ptr<const fe::RemeshResult> last;  // the report of the last applied remesh
  const fe::RemeshResult* scrolled_to = nullptr;  // the report the panel last scrolled into view
  std::int64_t last_part_id = 0;                 // of the part it remeshed
  int volume_job = 0;                            // "Show volume" while it runs (the remesh_volume layer)
};

struct RepairState {
  UnwarpSectionState unwarp;
  RelaxSectionState relax;
  FillSectionState fill;
  RemeshSectionState remesh;
  bool holes_only = true;  // the Holes section lists holes only, not every loop
};

RepairState& repair_state(GuiState& gui);  // created on first use
/// The open FE document of `model`, or nullptr once it is closed: a job's completion looks its
/// document up again rather than holding a reference that closing would leave dangling.
MeshDocument* document_of(Workbench& wb, const std::shared_ptr<fe::FeModel>& model);
/// At a job's completion: the document to apply its result to, or nullptr after logging why
/// not (the job failed or was cancelled, the document was closed, its model changed meanwhile).
MeshDocument* finished_on(Workbench& wb, const Status& s, const std::weak_ptr<fe::FeModel>& target, std::uint64_t revision,
                          const std::string& what);

}  // namespace tessera::app
