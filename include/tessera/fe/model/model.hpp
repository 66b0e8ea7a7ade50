#pragma once
// The FE shell model (thesis §1.3, §2.1.2): nodes with file IDs, shell elements (triangles and
// quads) with IDs and parts, parts with names and properties, selection sets, per-node and
// per-element attributes, and the original deck text for lossless write-back.
//
// Storage is node-indexed (structure of arrays): a node exists once however many parts or
// non-manifold edges use it, so moving it moves it everywhere. OpenMesh patches are built on
// demand from it (fe/topology_patch.hpp). Positions are always global coordinates: readers resolve
// CP coordinate systems and writers convert back.
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tessera/core/bounds.hpp"
#include "tessera/fe/model/model_attributes.hpp"
#include "tessera/fe/model/model_source.hpp"

namespace tessera::fe {

/// A part: Nastran PID (PSHELL/PCOMP), LS-DYNA *PART, Abaqus ELSET of shells, or a mesh file.
struct Part {
  std::int64_t id = 0;          // file id (PID)
  std::string name;             // title / ELSET name / Femap or HyperMesh comment, may be empty
  std::string property;         // property card or section keyword: "PSHELL", "PCOMP", "*PART", ...
  double thickness = 0.0;       // shell thickness when the property gives one, else 0
  std::int64_t material_id = 0; // MID1 / MID of the property, 0 if none
};

/// A rectangular, cylindrical or spherical coordinate system (CORD1x/CORD2x), resolved to global.
struct CoordSystem {
  std::int64_t id = 0;
  char type = 'R';                  // 'R' rectangular, 'C' cylindrical (r, theta deg, z), 'S' spherical (r, theta, phi deg)
  glm::dvec3 origin{0.0};           // global
  glm::dmat3 axes{1.0};             // columns: local x, y, z unit vectors in global coordinates
  glm::dvec3 to_global(const glm::dvec3& local) const;
  glm::dvec3 to_local(const glm::dvec3& global) const;
};

/// A named set (EntitySet, not to be confused with mol::Selection, the parsed expression) of nodes, shells and parts (indices), e.g. an Abaqus *NSET/*ELSET or a GUI pick.
struct EntitySet {
  std::string name;
  std::vector<std::int32_t> nodes;
  std::vector<std::int32_t> shells;
  std::vector<std::int32_t> parts;
};

/// A shell to add: corner node indices ([3] = -1 for triangles) and its part index.
struct NewShell {
  std::array<std::int32_t, 4> corners{-1, -1, -1, -1};
  std::int32_t part = 0;
};

class FeModel {
 public:
  // ---- nodes ----
  std::size_t node_count() const { return node_ids_.size(); }
  glm::dvec3 node_position(std::size_t node) const { return positions_[node]; }  // global (CP resolved)
  std::int64_t node_id(std::size_t node) const { return node_ids_[node]; }
  std::int64_t node_cp(std::size_t node) const { return node_cp_[node]; }  // input coordinate system id, 0 = global
  std::int64_t node_cd(std::size_t node) const { return node_cd_[node]; }  // displacement system id
  std::span<const glm::dvec3> node_positions() const { return positions_; }
  std::int32_t find_node(std::int64_t id) const;  // index of a file id, -1 if absent (O(log n))

  // ---- shells ----
  std::size_t shell_count() const { return shell_ids_.size(); }
  int shell_corner_count(std::size_t s) const { return corners_[s][3] < 0 ? 3 : 4; }
  std::array<std::int32_t, 4> shell_corners(std::size_t s) const { return corners_[s]; }  // [3] = -1 for triangles
  std::int64_t shell_id(std::size_t s) const { return shell_ids_[s]; }
  std::int32_t shell_part(std::size_t s) const { return shell_part_[s]; }  // index into parts
  const std::string& shell_type(std::size_t s) const { return type_names_[shell_type_[s]]; }  // "CQUAD4", "S4R", ...
  /// Midside nodes of CQUAD8/CTRIA6/S8R... (-1 where absent); all -1 for linear shells.
  std::array<std::int32_t, 4> shell_midside(std::size_t s) const;
  std::int32_t find_shell(std::int64_t id) const;  // index of an element id, -1 if absent

  // ---- parts ----
  std::size_t part_count() const { return parts_.size(); }
  const Part& part(std::size_t p) const { return parts_[p]; }
  /// Editable part (name, thickness); an existing property card is still written back as read.
  Part& part(std::size_t p) { return parts_[p]; }
  std::int32_t find_part(std::int64_t id) const;  // index of a PID, -1 if absent
  std::vector<std::int32_t> part_shells(std::int32_t part) const;

  // ---- coordinate systems, selections, attributes ----
  const std::vector<CoordSystem>& coord_systems() const { return coords_; }
  const CoordSystem* find_coord_system(std::int64_t id) const;  // nullptr for 0 / unknown
  std::vector<EntitySet>& entity_sets() { return entity_sets_; }
  const std::vector<EntitySet>& entity_sets() const { return entity_sets_; }
  AttributeSet& node_attributes() { return node_attr_; }
  const AttributeSet& node_attributes() const { return node_attr_; }
  AttributeSet& shell_attributes() { return shell_attr_; }
  const AttributeSet& shell_attributes() const { return shell_attr_; }

  Bounds bounds() const;  // of all nodes
  std::int64_t max_node_id() const { return max_node_id_; }
  std::int64_t max_element_id() const { return max_element_id_; }  // over shells and kept non-shell elements
  std::int64_t max_part_id() const;

  // ---- editing (each edit marks what it touched so the writer regenerates only that) ----
  /// Moves nodes[i] to positions[i] (global); returns the old positions, so
  /// apply_node_moves(nodes, old) undoes it. Throws std::out_of_range on a bad index.
  std::vector<glm::dvec3> apply_node_moves(std::span<const std::int32_t> nodes, std::span<const glm::dvec3> positions);
  /// New node (global position) with id max_node_id()+1 unless given; returns its index.
  std::int32_t add_node(const glm::dvec3& position, std::int64_t id = 0);
  /// New shell with id max_element_id()+1 unless given; type "" = CQUAD4/CTRIA3 by corner count.
  std::int32_t add_shell(const NewShell& shell, std::int64_t id = 0, const std::string& type = "");
  /// New part with id max_part_id()+1 unless part.id != 0; returns its index.
  std::int32_t add_part(Part part);
  /// Removes every shell of `part` and adds `shells` to it (remeshing, hole filling); old shell ids
  /// are reused in order where possible. Indices of other shells may change (stable order kept).
  void replace_part_shells(std::int32_t part, std::span<const NewShell> shells);
  /// New corner nodes of shell s (same corner count; welding coincident nodes). Marks it modified.
  void set_shell_corners(std::size_t s, const std::array<std::int32_t, 4>& corners);
  /// Removes shells (indices); keeps the relative order of the rest.
  void remove_shells(std::span<const std::int32_t> shells);
  /// What a batch of node moves replaced, so an undo restores the nodes exactly: positions and
  /// whether each node was already modified (a node moved back is written byte for byte again).
  struct NodeState {
    std::vector<std::int32_t> nodes;
    std::vector<glm::dvec3> positions;
    std::vector<std::uint8_t> modified;
  };
  NodeState node_state(std::span<const std::int32_t> nodes) const;
  void restore_node_state(const NodeState& state);
  /// Becomes `snapshot` (a copy taken earlier: undo of an edit that adds or removes shells) with
  /// a revision newer than both, so no view built from either state takes it for current.
  void restore(const FeModel& snapshot);
  /// Counts edits; views compare it with the revision they were built from.
  std::uint64_t revision() const { return revision_; }

  // ---- write-back support ----
  const std::shared_ptr<const DeckSource>& source() const { return source_; }
  bool node_modified(std::size_t node) const { return node_dirty_[node] != 0; }
  bool shell_modified(std::size_t s) const { return shell_dirty_[s] != 0; }
  std::int32_t shell_origin(std::size_t s) const { return shell_origin_[s]; }  // shell index at read time, -1 if new
  std::int32_t node_origin(std::size_t n) const { return n < source_node_count_ ? std::int32_t(n) : -1; }
  std::size_t source_node_count() const { return source_node_count_; }  // nodes at read time (the first ones)
  std::size_t source_part_count() const { return source_part_count_; }  // parts at read time (the first ones)

  // ---- building (readers) ----
  /// Appends a node as read; `position` is global. Does not mark it modified.
  std::int32_t push_node(std::int64_t id, const glm::dvec3& position, std::int64_t cp = 0, std::int64_t cd = 0);
  /// Appends a shell as read. `type` is interned. Does not mark it modified.
  std::int32_t push_shell(std::int64_t id, std::int32_t part, const std::array<std::int32_t, 4>& corners,
                          std::string_view type, const std::array<std::int32_t, 4>& midside = {-1, -1, -1, -1});
  std::int32_t push_part(Part part);
  void push_coord_system(const CoordSystem& cs) { coords_.push_back(cs); }
  void note_element_id(std::int64_t id) { if (id > max_element_id_) max_element_id_ = id; }
  void reserve(std::size_t nodes, std::size_t shells);
  /// Called by readers at the end: freezes what was read as the unmodified source state.
  void finish_read(std::shared_ptr<const DeckSource> source);

 private:
  void build_node_lookup() const;
  void build_shell_lookup() const;
  std::int32_t intern_type(std::string_view type);

  std::vector<std::int64_t> node_ids_;
  std::vector<glm::dvec3> positions_;
  std::vector<std::int32_t> node_cp_, node_cd_;  // coordinate system ids fit 31 bits
  std::vector<std::uint8_t> node_dirty_;

  std::vector<std::int64_t> shell_ids_;
  std::vector<std::array<std::int32_t, 4>> corners_;
  std::vector<std::int32_t> shell_part_;
  std::vector<std::uint16_t> shell_type_;
  std::vector<std::array<std::int32_t, 4>> midside_;  // empty unless some shell has midside nodes
  std::vector<std::uint8_t> shell_dirty_;
  std::vector<std::int32_t> shell_origin_;
  std::vector<std::string> type_names_;

  std::vector<Part> parts_;
  std::vector<CoordSystem> coords_;
  std::vector<EntitySet> entity_sets_;
  AttributeSet node_attr_, shell_attr_;

  std::uint64_t revision_ = 0;
  std::int64_t max_node_id_ = 0, max_element_id_ = 0;
  std::size_t source_node_count_ = 0, source_part_count_ = 0;
  std::shared_ptr<const DeckSource> source_;

  // Lazily built id -> index lookups (sorted (id, index) pairs); reset by edits that add ids.
  mutable std::vector<std::pair<std::int64_t, std::int32_t>> node_lookup_, shell_lookup_;
  mutable bool node_lookup_valid_ = false, shell_lookup_valid_ = false;
};

}  // namespace tessera::fe
