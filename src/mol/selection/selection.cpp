// Evaluation of a parsed selection as one byte-mask per atom, bottom up.
#include "tessera/mol/selection/selection.hpp"

#include <algorithm>
#include <cctype>
#include <optional>

#include <glm/glm.hpp>

#include "selection_node.hpp"
#include "tessera/core/spatial_grid.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/structure/element.hpp"

namespace tessera::mol {
namespace {

using detail::NodeKind;
using detail::SelectionNode;
using Mask = std::vector<std::uint8_t>;

bool glob_match(const char* p, const char* s) {
  // '*' any run, '?' one character; iterative with backtracking to the last star.
  const char *star = nullptr, *resume = nullptr;
  while (*s) {
    if (*p == '?' || *p == *s) { ++p; ++s; }
    else if (*p == '*') { star = p++; resume = s; }
    else if (star) { p = star + 1; s = ++resume; }
    else return false;
  }
  while (*p == '*') ++p;
  return *p == '\0';
}

bool matches(const std::vector<detail::Pattern>& pats, const std::string& v) {
  for (const auto& p : pats)
    if (p.glob ? glob_match(p.text.c_str(), v.c_str()) : p.text == v) return true;
  return false;
}

bool is_backbone_name(AtomClass c, const std::string& n) {
  if (c == AtomClass::protein) return n == "N" || n == "CA" || n == "C" || n == "O";
  if (c == AtomClass::nucleic)
    return n == "P" || n == "OP1" || n == "OP2" || n == "O1P" || n == "O2P" || n == "O5'" || n == "C5'" ||
           n == "C4'" || n == "C3'" || n == "O3'";
  return false;
}

// Backbone-attached hydrogens and terminal oxygens: neither backbone (N CA C O) nor sidechain.
bool is_backbone_extra(const std::string& n) {
  static const char* names[] = {"H", "HN", "HA", "HA1", "HA2", "HA3", "H1", "H2", "H3", "HT1", "HT2", "HT3",
                                "OXT", "OT1", "OT2", "OC1", "OC2", "O1", "O2"};
  for (const char* x : names)
    if (n == x) return true;
  return false;
}

bool test(const detail::NumberTest& t, double v) {
  if (t.range) return v >= t.lo && v <= t.hi;
  switch (t.op) {
    case detail::Compare::lt: return v < t.lo;
    case detail::Compare::le: return v <= t.lo;
    case detail::Compare::gt: return v > t.lo;
    case detail::Compare::ge: return v >= t.lo;
    case detail::Compare::eq: return v == t.lo;
    case detail::Compare::ne: return v != t.lo;
  }
  return false;
}

/// Minimum-image support for `within`: points wrapped into the cell, and the images of a point
/// set that can lie within `d` of a wrapped point (the 27 shifts by -1..1 cell vectors, kept when
/// inside the cell's bounding box grown by d).
struct Periodic {
  glm::dmat3 cell, inverse;
  glm::dvec3 lo{1e300}, hi{-1e300};
  explicit Periodic(const Box& box) : cell(glm::dmat3(box.matrix())), inverse(glm::inverse(cell)) {
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 corner = cell * glm::dvec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
      lo = glm::min(lo, corner);
      hi = glm::max(hi, corner);
    }
  }
  glm::vec3 wrap(const glm::vec3& p) const {
    glm::dvec3 f = inverse * glm::dvec3(p);
    f -= glm::floor(f);
    return glm::vec3(cell * f);
  }
  void add_images(const glm::vec3& p, double d, std::vector<glm::vec3>& out) const {
    const glm::dvec3 w(wrap(p));
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) {
          const glm::dvec3 q = w + cell * glm::dvec3(i, j, k);
          if (glm::all(glm::greaterThanEqual(q, lo - d)) && glm::all(glm::lessThanEqual(q, hi + d))) out.push_back(glm::vec3(q));
        }
  }
};

struct Evaluator {
  const Molecule& mol;
  std::span<const glm::vec3> pos;
  const Periodic* periodic = nullptr;

  Mask eval(const SelectionNode& n) const {
    const std::size_t count = mol.atom_count();
    Mask m(count, 0);
    switch (n.kind) {
      case NodeKind::all: std::fill(m.begin(), m.end(), 1); break;
      case NodeKind::none: break;
      case NodeKind::keyword:
        for (std::size_t i = 0; i < count; ++i) m[i] = keyword(n.keyword, i);
        break;
      case NodeKind::string_field:
        for (std::size_t i = 0; i < count; ++i) m[i] = matches(n.patterns, string_value(n.sfield, i));
        break;
      case NodeKind::number_field:
        for (std::size_t i = 0; i < count; ++i) {
          const double v = number_value(n.nfield, i);
          for (const auto& t : n.tests)
            if (test(t, v)) { m[i] = 1; break; }
        }
        break;
      case NodeKind::op_not:
        m = eval(*n.a);
        for (auto& b : m) b = !b;
        break;
      case NodeKind::op_and: {
        m = eval(*n.operands.front());
        for (std::size_t k = 1; k < n.operands.size(); ++k) {
          if (std::find(m.begin(), m.end(), 1) == m.end()) break;  // short-cut, e.g. before "within"
          const Mask r = eval(*n.operands[k]);
          for (std::size_t i = 0; i < count; ++i) m[i] &= r[i];
        }
        break;
      }
      case NodeKind::op_or: {
        m = eval(*n.operands.front());
        for (std::size_t k = 1; k < n.operands.size(); ++k) {
          const Mask r = eval(*n.operands[k]);
          for (std::size_t i = 0; i < count; ++i) m[i] |= r[i];
        }
        break;
      }
      case NodeKind::within: {
        const Mask inner = eval(*n.a);
        std::vector<glm::vec3> pts;
        for (std::size_t i = 0; i < count; ++i)
          if (inner[i]) {
            if (periodic) periodic->add_images(pos[i], n.distance, pts);
            else pts.push_back(pos[i]);
          }
        if (pts.empty()) break;
        const float d = float(n.distance);
        SpatialGrid grid(pts, std::max(d, 1.0f));
        for (std::size_t i = 0; i < count; ++i)
          m[i] = inner[i] || grid.any_within(periodic ? periodic->wrap(pos[i]) : pos[i], d);
        break;
      }
      case NodeKind::same_residue: {
        const Mask inner = eval(*n.a);
        for (const Residue& r : mol.residues) {
          const auto b = inner.begin() + r.first_atom, e = b + r.atom_count;
          if (std::find(b, e, 1) != e) std::fill(m.begin() + r.first_atom, m.begin() + r.first_atom + r.atom_count, 1);
        }
        break;
      }
      case NodeKind::same_chain: {
        const Mask inner = eval(*n.a);
        std::vector<std::uint8_t> hit(mol.chains.size(), 0);
        for (std::size_t i = 0; i < count; ++i)
          if (inner[i]) hit[mol.residue_of(i).chain] = 1;
        for (std::size_t i = 0; i < count; ++i) m[i] = hit[mol.residue_of(i).chain];
        break;
      }
    }
    return m;
  }

  std::uint8_t keyword(detail::Keyword k, std::size_t i) const {
    const AtomClass c = mol.classification[i];
    switch (k) {
      case detail::Keyword::protein: return c == AtomClass::protein;
      case detail::Keyword::nucleic: return c == AtomClass::nucleic;
      case detail::Keyword::water: return c == AtomClass::water;
      case detail::Keyword::ion: return c == AtomClass::ion;
      case detail::Keyword::ligand: return c == AtomClass::ligand;
      case detail::Keyword::backbone: return is_backbone_name(c, mol.name[i]);
      case detail::Keyword::sidechain:
        return c == AtomClass::protein && !is_backbone_name(c, mol.name[i]) && !is_backbone_extra(mol.name[i]);
      case detail::Keyword::hydrogen: return mol.element[i] == 1;
      case detail::Keyword::hetatm: return mol.hetatm[i] != 0;
    }
    return 0;
  }

  std::string string_value(detail::StringField f, std::size_t i) const {
    switch (f) {
      case detail::StringField::name: return mol.name[i];
      case detail::StringField::resname: return mol.resname(i);
      case detail::StringField::chain: return mol.chain_of(i).name;
      case detail::StringField::segid: return mol.chain_of(i).segid;
      case detail::StringField::element: return std::string(element_symbol(mol.element[i]));
    }
    return {};
  }

  double number_value(detail::NumberField f, std::size_t i) const {
    switch (f) {
      case detail::NumberField::resid: return mol.resid(i);
      case detail::NumberField::index: return double(i);
      case detail::NumberField::serial: return mol.serial[i];
      case detail::NumberField::x: return pos[i].x;
      case detail::NumberField::y: return pos[i].y;
      case detail::NumberField::z: return pos[i].z;
      case detail::NumberField::beta: return mol.b_factor[i];
      case detail::NumberField::occupancy: return mol.occupancy[i];
      case detail::NumberField::charge: return mol.charge[i];
      case detail::NumberField::mass: return mol.mass[i];
      case detail::NumberField::radius: return mol.radius[i];
    }
    return 0;
  }
};

bool uses_positions(const SelectionNode* n) {
  if (!n) return false;
  if (n->kind == NodeKind::within) return true;
  if (n->kind == NodeKind::number_field &&
      (n->nfield == detail::NumberField::x || n->nfield == detail::NumberField::y || n->nfield == detail::NumberField::z))
    return true;
  for (const auto& o : n->operands)
    if (uses_positions(o.get())) return true;
  return uses_positions(n->a.get()) || uses_positions(n->b.get());
}

}  // namespace

Selection::Selection(std::string text) : text_(std::move(text)), root_(detail::parse_selection(text_)) {}
Selection::~Selection() = default;
Selection::Selection(Selection&&) noexcept = default;
Selection& Selection::operator=(Selection&&) noexcept = default;

bool Selection::depends_on_positions() const { return uses_positions(root_.get()); }

std::vector<std::uint8_t> Selection::mask(const Molecule& mol, std::span<const glm::vec3> positions, const Box* box) const {
  if (positions.size() != mol.atom_count())
    throw Error(StatusCode::invalid_input, "selection: " + std::to_string(positions.size()) + " positions for " +
                                               std::to_string(mol.atom_count()) + " atoms");
  std::optional<Periodic> periodic;
  if (box && box->present && box->lengths[0] > 0 && box->lengths[1] > 0 && box->lengths[2] > 0) periodic.emplace(*box);
  return Evaluator{mol, positions, periodic ? &*periodic : nullptr}.eval(*root_);
}

std::vector<std::uint32_t> Selection::evaluate(const Molecule& mol, std::span<const glm::vec3> positions, const Box* box) const {
  const Mask m = mask(mol, positions, box);
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < m.size(); ++i)
    if (m[i]) out.push_back(i);
  return out;
}

std::vector<std::uint32_t> select(const Molecule& mol, const std::string& text) { return Selection(text).evaluate(mol); }

}  // namespace tessera::mol
