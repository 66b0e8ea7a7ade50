#include "tessera/app/param_tables.hpp"

#include <array>

#include "tessera/app/atom_representation.hpp"
#include "tessera/app/cartoon_representation.hpp"
#include "tessera/app/haptics_representation.hpp"
#include "tessera/haptics/haptic_controller.hpp"
#include "tessera/haptics/servo_loop.hpp"
#include "tessera/haptics/virtual_device.hpp"
#include "tessera/mol/haptics/contact_params.hpp"
#include "tessera/mol/haptics/tracking_target.hpp"
#include "tessera/app/layers/quality_layer.hpp"
#include "tessera/app/layers/remesh_volume_layer.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/mesh_representation.hpp"
#include "tessera/app/pathlines_representation.hpp"
#include "tessera/app/ses_representation.hpp"
#include "tessera/app/solvent_filter_representation.hpp"
#include "tessera/fe/deviation/deviation.hpp"
#include "tessera/fe/features/features.hpp"
#include "tessera/fe/holes/fill_holes.hpp"
#include "tessera/fe/holes/fill_minimal.hpp"
#include "tessera/fe/holes/semantic_hole.hpp"
#include "tessera/fe/holes/weld.hpp"
#include "tessera/fe/holes/holes.hpp"
#include "tessera/fe/quality/quality_profile.hpp"
#include "tessera/fe/quality/quality_warp.hpp"
#include "tessera/fe/relax/relax.hpp"
#include "tessera/fe/relax/relax_local.hpp"
#include "tessera/fe/remesh/distance_volume.hpp"
#include "tessera/fe/remesh/remesh.hpp"
#include "tessera/fe/topology/topology.hpp"
#include "tessera/fe/unwarp/unwarp.hpp"
#include "tessera/mol/analysis/rmsd.hpp"
#include "tessera/mol/cartoon/cartoon.hpp"
#include "tessera/mol/analysis/rmsf.hpp"
#include "tessera/mol/structure/bonds.hpp"
#include "tessera/mol/structure/secondary_structure.hpp"
#include "tessera/mol/surface/reduced_surface.hpp"
#include "tessera/mol/solvent/pathline_clusters.hpp"
#include "tessera/mol/solvent/pathline_openings.hpp"
#include "tessera/mol/solvent/pathlines.hpp"
#include "tessera/dti/tracking_fields.hpp"
#include "tessera/app/layers/fa_slice_layer.hpp"
#include "tessera/app/layers/fibres_layer.hpp"

namespace tessera::app {

std::span<const FieldList* const> all_param_tables() {
  static const std::array<const FieldList*, 44> tables = {
      &mol::rmsd_fields,          &mol::rmsf_fields,           &mol::bond_fields,          &mol::dssp_fields,          &mol::cartoon_fields,
      &cartoon_representation_fields, &mol::reduced_surface_fields, &ses_representation_fields,
      &fe::topology_fields,       &fe::metric_limits_fields,   &fe::warp_highlight_fields, &atom_representation_fields,
      &mesh_representation_fields, &quality_layer_fields,      &part_filter_fields,
      &fe::feature_fields,        &fe::unwarp_fields,          &fe::relax_fields,          &fe::relax_local_fields,
      &fe::deviation_fields,      &fe::hole_fields,            &fe::minimal_fill_fields,
      &fe::front_fill_fields,     &fe::fill_fields,
      &fe::semantic_hole_fields,  &fe::weld_fields,            &fe::volume_fields,         &fe::remesh_fields,
      &remesh_volume_layer_fields,
      &haptics_representation_fields, &haptics::haptic_coupling_fields, &mol::haptic_tracking_fields,
      &mol::haptics::haptic_contact_fields, &mol::haptics::haptic_charge_fields, &haptics::virtual_hand_fields,
      &haptics::servo_fields,
      &mol::pathline_fields,      &mol::pathline_cluster_fields, &mol::pathline_opening_fields,
      &pathlines_representation_fields, &solvent_filter_representation_fields,
      &dti::tracking_fields,      &fa_slice_fields,            &fibres_fields};
  return tables;
}

const FieldList* find_param_table(std::string_view name) {
  for (const FieldList* t : all_param_tables())
    if (t->name() == name) return t;
  return nullptr;
}

std::string param_tables_markdown() {
  std::string s;
  for (const FieldList* t : all_param_tables()) s += "### " + t->name() + "\n\n" + t->title() + ".\n\n" + markdown_table(*t) + "\n";
  return s;
}

}  // namespace tessera::app
