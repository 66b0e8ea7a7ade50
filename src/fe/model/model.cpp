// FeModel storage, lookups and edits.
#include "tessera/fe/model/model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace tessera::fe {

// ---- coordinate systems ----

glm::dvec3 CoordSystem::to_global(const glm::dvec3& l) const {
  glm::dvec3 c = l;
  if (type == 'C') {
    const double t = glm::radians(l.y);
    c = {l.x * std::cos(t), l.x * std::sin(t), l.z};
  } else if (type == 'S') {
    const double t = glm::radians(l.y), p = glm::radians(l.z);
    c = {l.x * std::sin(t) * std::cos(p), l.x * std::sin(t) * std::sin(p), l.x * std::cos(t)};
  }
  return origin + axes * c;
}

glm::dvec3 CoordSystem::to_local(const glm::dvec3& g) const {
  const glm::dvec3 c = glm::transpose(axes) * (g - origin);  // axes are orthonormal
  if (type == 'C') {
    const double r = std::hypot(c.x, c.y);
    return {r, r > 0 ? glm::degrees(std::atan2(c.y, c.x)) : 0.0, c.z};
  }
  if (type == 'S') {
    const double r = glm::length(c);
    if (r == 0) return {0, 0, 0};
    const double t = glm::degrees(std::acos(std::clamp(c.z / r, -1.0, 1.0)));
    const double p = std::hypot(c.x, c.y) > 0 ? glm::degrees(std::atan2(c.y, c.x)) : 0.0;
    return {r, t, p};
  }
  return c;
}

// ---- lookups ----

namespace {
std::int32_t lookup(const std::vector<std::pair<std::int64_t, std::int32_t>>& table, std::int64_t id) {
  auto it = std::lower_bound(table.begin(), table.end(), std::pair<std::int64_t, std::int32_t>{id, INT32_MIN});
  return it != table.end() && it->first == id ? it->second : -1;
}
void build_lookup(std::vector<std::pair<std::int64_t, std::int32_t>>& table, const std::vector<std::int64_t>& ids) {
  table.resize(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) table[i] = {ids[i], std::int32_t(i)};
  std::sort(table.begin(), table.end());
}
}  // namespace

void FeModel::build_node_lookup() const {
  if (!node_lookup_valid_) build_lookup(node_lookup_, node_ids_);
  node_lookup_valid_ = true;
}
void FeModel::build_shell_lookup() const {
  if (!shell_lookup_valid_) build_lookup(shell_lookup_, shell_ids_);
  shell_lookup_valid_ = true;
}
std::int32_t FeModel::find_node(std::int64_t id) const { build_node_lookup(); return lookup(node_lookup_, id); }
std::int32_t FeModel::find_shell(std::int64_t id) const { build_shell_lookup(); return lookup(shell_lookup_, id); }

std::int32_t FeModel::find_part(std::int64_t id) const {
  for (std::size_t p = 0; p < parts_.size(); ++p)
    if (parts_[p].id == id) return std::int32_t(p);
  return -1;
}

std::int64_t FeModel::max_part_id() const {
  std::int64_t m = 0;
  for (const auto& p : parts_) m = std::max(m, p.id);
  return m;
}

std::vector<std::int32_t> FeModel::part_shells(std::int32_t part) const {
  std::vector<std::int32_t> out;
  for (std::size_t s = 0; s < shell_part_.size(); ++s)
    if (shell_part_[s] == part) out.push_back(std::int32_t(s));
  return out;
}

const CoordSystem* FeModel::find_coord_system(std::int64_t id) const {
  if (id == 0) return nullptr;
  for (const auto& c : coords_)
    if (c.id == id) return &c;
  return nullptr;
}

std::array<std::int32_t, 4> FeModel::shell_midside(std::size_t s) const {
  return midside_.empty() ? std::array<std::int32_t, 4>{-1, -1, -1, -1} : midside_[s];
}

Bounds FeModel::bounds() const {
  Bounds b;
  for (const auto& p : positions_) b.add(p);
  return b;
}

// ---- building ----

namespace {
// Million-entry arrays: ask for transparent huge pages before first touch; page faults on 4 KiB
// pages cost more than parsing the deck (THP is "madvise" on common distributions).
template <class V> void reserve_huge(V& v, std::size_t n) {
  v.reserve(n);
#ifdef __linux__
  const std::size_t bytes = v.capacity() * sizeof(typename V::value_type);
  if (bytes < (8u << 20)) return;
  const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(v.data()), huge = 2u << 20;
  const std::uintptr_t b = (a + huge - 1) & ~(huge - 1), e = (a + bytes) & ~(huge - 1);
  if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#endif
}
}  // namespace

void FeModel::reserve(std::size_t nodes, std::size_t shells) {
  reserve_huge(node_ids_, nodes); reserve_huge(positions_, nodes); reserve_huge(node_cp_, nodes); reserve_huge(node_cd_, nodes);
  reserve_huge(node_dirty_, nodes);
  reserve_huge(shell_ids_, shells); reserve_huge(corners_, shells); reserve_huge(shell_part_, shells);
  reserve_huge(shell_type_, shells); reserve_huge(shell_dirty_, shells); reserve_huge(shell_origin_, shells);
}

std::int32_t FeModel::intern_type(std::string_view type) {
  for (std::size_t i = 0; i < type_names_.size(); ++i)
    if (type_names_[i] == type) return std::int32_t(i);
  type_names_.emplace_back(type);
  return std::int32_t(type_names_.size() - 1);
}

std::int32_t FeModel::push_node(std::int64_t id, const glm::dvec3& position, std::int64_t cp, std::int64_t cd) {
  node_ids_.push_back(id);
  positions_.push_back(position);
  node_cp_.push_back(std::int32_t(cp));
  node_cd_.push_back(std::int32_t(cd));
  node_dirty_.push_back(0);
  max_node_id_ = std::max(max_node_id_, id);
  node_lookup_valid_ = false;
  return std::int32_t(node_ids_.size() - 1);
}

std::int32_t FeModel::push_shell(std::int64_t id, std::int32_t part, const std::array<std::int32_t, 4>& corners,
                                 std::string_view type, const std::array<std::int32_t, 4>& midside) {
  const std::int32_t t = (!type_names_.empty() && type_names_.back() == type) ? std::int32_t(type_names_.size() - 1)
                                                                              : intern_type(type);
  shell_ids_.push_back(id);
  corners_.push_back(corners);
  shell_part_.push_back(part);
  shell_type_.push_back(std::uint16_t(t));
  shell_dirty_.push_back(0);
  shell_origin_.push_back(-1);
  const bool has_mid = midside[0] >= 0 || midside[1] >= 0 || midside[2] >= 0 || midside[3] >= 0;
  if (has_mid || !midside_.empty()) {
    midside_.resize(shell_ids_.size() - 1, {-1, -1, -1, -1});
    midside_.push_back(midside);
  }
  max_element_id_ = std::max(max_element_id_, id);
  shell_lookup_valid_ = false;
  return std::int32_t(shell_ids_.size() - 1);
}

std::int32_t FeModel::push_part(Part part) {
  parts_.push_back(std::move(part));
  return std::int32_t(parts_.size() - 1);
}

void FeModel::finish_read(std::shared_ptr<const DeckSource> source) {
  source_ = std::move(source);
  source_node_count_ = node_ids_.size();
  source_part_count_ = parts_.size();
  for (std::size_t s = 0; s < shell_origin_.size(); ++s) shell_origin_[s] = std::int32_t(s);
  std::fill(node_dirty_.begin(), node_dirty_.end(), 0);
  std::fill(shell_dirty_.begin(), shell_dirty_.end(), 0);
  if (!midside_.empty()) midside_.resize(shell_ids_.size(), {-1, -1, -1, -1});
  node_attr_.resize(node_ids_.size());
  shell_attr_.resize(shell_ids_.size());
}

// ---- editing ----

std::vector<glm::dvec3> FeModel::apply_node_moves(std::span<const std::int32_t> nodes, std::span<const glm::dvec3> positions) {
  if (nodes.size() != positions.size()) throw std::out_of_range("apply_node_moves: nodes and positions differ in size");
  for (auto n : nodes)
    if (n < 0 || std::size_t(n) >= positions_.size()) throw std::out_of_range("apply_node_moves: bad node index");
  std::vector<glm::dvec3> old(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    old[i] = positions_[nodes[i]];
    positions_[nodes[i]] = positions[i];
    node_dirty_[nodes[i]] = 1;
  }
  ++revision_;
  return old;
}

FeModel::NodeState FeModel::node_state(std::span<const std::int32_t> nodes) const {
  NodeState st;
  st.nodes.assign(nodes.begin(), nodes.end());
  for (auto n : nodes) {
    if (n < 0 || std::size_t(n) >= positions_.size()) throw std::out_of_range("node_state: bad node index");
    st.positions.push_back(positions_[n]);
    st.modified.push_back(node_dirty_[n]);
  }
  return st;
}

void FeModel::restore_node_state(const NodeState& st) {
  for (std::size_t i = 0; i < st.nodes.size(); ++i) {
    const auto n = st.nodes[i];
    if (n < 0 || std::size_t(n) >= positions_.size()) throw std::out_of_range("restore_node_state: bad node index");
    positions_[n] = st.positions[i];
    node_dirty_[n] = st.modified[i];
  }
  ++revision_;
}

std::int32_t FeModel::add_node(const glm::dvec3& position, std::int64_t id) {
  ++revision_;
  if (id == 0) id = max_node_id_ + 1;
  const std::int32_t n = push_node(id, position, 0, 0);
  node_dirty_[n] = 1;
  node_attr_.resize(node_ids_.size());
  return n;
}

std::int32_t FeModel::add_shell(const NewShell& shell, std::int64_t id, const std::string& type) {
  ++revision_;
  const int nc = shell.corners[3] < 0 ? 3 : 4;
  for (int k = 0; k < nc; ++k)
    if (shell.corners[k] < 0 || std::size_t(shell.corners[k]) >= node_ids_.size())
      throw std::out_of_range("add_shell: bad corner node index");
  if (shell.part < 0 || std::size_t(shell.part) >= parts_.size()) throw std::out_of_range("add_shell: bad part index");
  if (id == 0) id = max_element_id_ + 1;
  const std::string t = !type.empty() ? type : (nc == 3 ? "CTRIA3" : "CQUAD4");
  const std::int32_t s = push_shell(id, shell.part, shell.corners, t);
  shell_dirty_[s] = 1;
  shell_attr_.resize(shell_ids_.size());
  return s;
}

std::int32_t FeModel::add_part(Part part) {
  ++revision_;
  if (part.id == 0) part.id = max_part_id() + 1;
  if (part.property.empty()) part.property = "PSHELL";
  return push_part(std::move(part));
}

void FeModel::remove_shells(std::span<const std::int32_t> shells) {
  ++revision_;
  std::vector<bool> keep(shell_ids_.size(), true);
  for (auto s : shells)
    if (s >= 0 && std::size_t(s) < keep.size()) keep[s] = false;
  std::size_t o = 0;
  for (std::size_t s = 0; s < keep.size(); ++s) {
    if (!keep[s]) continue;
    shell_ids_[o] = shell_ids_[s]; corners_[o] = corners_[s]; shell_part_[o] = shell_part_[s];
    shell_type_[o] = shell_type_[s]; shell_dirty_[o] = shell_dirty_[s]; shell_origin_[o] = shell_origin_[s];
    if (!midside_.empty()) midside_[o] = midside_[s];
    ++o;
  }
  shell_ids_.resize(o); corners_.resize(o); shell_part_.resize(o); shell_type_.resize(o);
  shell_dirty_.resize(o); shell_origin_.resize(o);
  if (!midside_.empty()) midside_.resize(o);
  shell_attr_.compact(keep);
  shell_lookup_valid_ = false;
}

void FeModel::replace_part_shells(std::int32_t part, std::span<const NewShell> shells) {
  std::vector<std::int32_t> old = part_shells(part);
  std::vector<std::int64_t> ids;
  for (auto s : old) ids.push_back(shell_ids_[s]);
  remove_shells(old);
  for (std::size_t i = 0; i < shells.size(); ++i) {
    NewShell ns = shells[i];
    ns.part = part;
    add_shell(ns, i < ids.size() ? ids[i] : 0);
  }
}

void FeModel::set_shell_corners(std::size_t s, const std::array<std::int32_t, 4>& corners) {
  if (s >= corners_.size()) throw std::out_of_range("set_shell_corners: no shell " + std::to_string(s));
  for (int k = 0; k < shell_corner_count(s); ++k)
    if (corners[std::size_t(k)] < 0 || std::size_t(corners[std::size_t(k)]) >= node_ids_.size())
      throw std::out_of_range("set_shell_corners: no node " + std::to_string(corners[std::size_t(k)]));
  if ((corners[3] < 0) != (corners_[s][3] < 0)) throw std::out_of_range("set_shell_corners: the corner count must stay");
  ++revision_;
  corners_[s] = corners;
  shell_dirty_[s] = 1;
}

void FeModel::restore(const FeModel& snapshot) {
  const std::uint64_t next = std::max(revision_, snapshot.revision_) + 1;
  *this = snapshot;
  revision_ = next;
}

}  // namespace tessera::fe
