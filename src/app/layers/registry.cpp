#include "tessera/app/layers/registry.hpp"

#include <functional>

#include "tessera/app/layers/atom_layer.hpp"
#include "tessera/app/layers/cartoon_layer.hpp"
#include "tessera/app/layers/deviation_layer.hpp"
#include "tessera/app/dti_document.hpp"
#include "tessera/app/layers/fa_slice_layer.hpp"
#include "tessera/app/layers/features_layer.hpp"
#include "tessera/app/layers/fibres_layer.hpp"
#include "tessera/app/layers/haptics_layer.hpp"
#include "tessera/app/layers/holes_layer.hpp"
#include "tessera/app/layers/quality_layer.hpp"
#include "tessera/app/layers/remesh_before_layer.hpp"
#include "tessera/app/layers/remesh_volume_layer.hpp"
#include "tessera/app/layers/pathlines_layer.hpp"
#include "tessera/app/layers/ses_layer.hpp"
#include "tessera/app/layers/solvent_filter_layer.hpp"
#include "tessera/app/layers/surface_layer.hpp"
#include "tessera/app/layers/topology_edges_layer.hpp"
#include "tessera/app/layers/warp_diagonals_layer.hpp"
#include "tessera/core/status.hpp"

namespace tessera::app {

namespace {

template <class Doc>
struct Entry {
  LayerTypeInfo info;
  std::function<std::unique_ptr<Layer>(Doc&)> make;
};

// One row per layer type.
const std::vector<Entry<MeshDocument>>& mesh_entries() {
  static const std::vector<Entry<MeshDocument>> e = {
      {{"surface", "surface and element edges"}, [](MeshDocument& d) { return std::make_unique<SurfaceLayer>(d); }},
      {{"quality", "quality colours"}, [](MeshDocument& d) { return std::make_unique<QualityLayer>(d); }},
      {{"boundary_edges", "boundary edges"}, [](MeshDocument& d) { return std::make_unique<TopologyEdgesLayer>(d, TopologyEdges::boundary); }},
      {{"nonmanifold_edges", "T-joint edges"}, [](MeshDocument& d) { return std::make_unique<TopologyEdgesLayer>(d, TopologyEdges::nonmanifold); }},
      {{"warp_diagonals", "warped quad diagonals (Fig. 2.11)"}, [](MeshDocument& d) { return std::make_unique<WarpDiagonalsLayer>(d); }},
      {{"features", "feature lines and corners"}, [](MeshDocument& d) { return std::make_unique<FeaturesLayer>(d); }},
      {{"deviation", "deviation map (Fig. 2.18)"}, [](MeshDocument& d) { return std::make_unique<DeviationLayer>(d); }},
      {{"holes", "boundary loops: holes and outer boundaries"}, [](MeshDocument& d) { return std::make_unique<HolesLayer>(d); }},
      {{"remesh_volume", "remesh distance volume (Repair > Remeshing > Show volume)"}, [](MeshDocument& d) { return std::make_unique<RemeshVolumeLayer>(d); }},
      {{"remesh_before", "the part before the last remesh (Repair > Remeshing)"}, [](MeshDocument& d) { return std::make_unique<RemeshBeforeLayer>(d); }},
  };
  return e;
}

const std::vector<Entry<MoleculeDocument>>& molecule_entries() {
  static const std::vector<Entry<MoleculeDocument>> e = [] {
    std::vector<Entry<MoleculeDocument>> v;
    for (int i = 0; i < atom_style_count; ++i) {
      const AtomStyle s = AtomStyle(i);
      v.push_back({{to_string(s), to_string(s)}, [s](MoleculeDocument& d) { return std::make_unique<AtomLayer>(d, s); }});
    }
    v.push_back({{"cartoon", "cartoon (ribbons, arrows, tubes)"}, [](MoleculeDocument& d) { return std::make_unique<CartoonLayer>(d); }});
    v.push_back({{"ses", "solvent excluded surface (reduced surface, ray cast)"}, [](MoleculeDocument& d) { return std::make_unique<SesLayer>(d); }});
    v.push_back({{"solvent_filter", "solvent filter: radius, charge, distance, speed (thesis §3.6.1)"},
                 [](MoleculeDocument& d) { return std::make_unique<SolventFilterLayer>(d); }});
    v.push_back({{"haptics", "haptic stylus: atom tracking and surface feel"}, [](MoleculeDocument& d) { return std::make_unique<HapticsLayer>(d); }});
    v.push_back({{"pathlines", "solvent pathlines through a region (direct or clustered)"}, [](MoleculeDocument& d) { return std::make_unique<PathlinesLayer>(d); }});
    return v;
  }();
  return e;
}

const std::vector<Entry<DtiDocument>>& dti_entries() {
  static const std::vector<Entry<DtiDocument>> e = {
      {{"fa_slice", "FA slice (axis-aligned, under the fibres)"}, [](DtiDocument& d) { return std::make_unique<FaSliceLayer>(d); }},
      {{"fibres", "fibre tracks: hyperstreamlines or streamlines"}, [](DtiDocument& d) { return std::make_unique<FibresLayer>(d); }},
  };
  return e;
}

template <class Doc>
std::unique_ptr<Layer> make(const std::vector<Entry<Doc>>& entries, const std::string& type, Doc& doc, const char* what) {
  for (const auto& e : entries)
    if (type == e.info.type) return e.make(doc);
  std::string known;
  for (const auto& e : entries) known += std::string(known.empty() ? "" : ", ") + e.info.type;
  throw Error(StatusCode::invalid_input, std::string("session: unknown ") + what + " \"" + type + "\" (expected " + known + ")");
}

template <class Doc>
std::vector<LayerTypeInfo> infos(const std::vector<Entry<Doc>>& entries) {
  std::vector<LayerTypeInfo> v;
  for (const auto& e : entries) v.push_back(e.info);
  return v;
}

}  // namespace

const std::vector<LayerTypeInfo>& mesh_layer_types() {
  static const auto v = infos(mesh_entries());
  return v;
}

const std::vector<LayerTypeInfo>& molecule_layer_types() {
  static const auto v = infos(molecule_entries());
  return v;
}

const std::vector<LayerTypeInfo>& dti_layer_types() {
  static const auto v = infos(dti_entries());
  return v;
}

std::unique_ptr<Layer> make_dti_layer(const std::string& type, DtiDocument& doc) { return make(dti_entries(), type, doc, "DTI layer"); }

std::unique_ptr<Layer> make_mesh_layer(const std::string& type, MeshDocument& doc) {
  return make(mesh_entries(), type, doc, "mesh layer");
}

std::unique_ptr<Layer> make_molecule_layer(const std::string& type, MoleculeDocument& doc) {
  return make(molecule_entries(), type, doc, "atom representation");
}

}  // namespace tessera::app
