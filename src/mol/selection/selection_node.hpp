#pragma once
// Parsed form of a selection (private to selection*.cpp).
#include <memory>
#include <string>
#include <vector>

namespace tessera::mol::detail {

enum class NodeKind { all, none, keyword, string_field, number_field, op_not, op_and, op_or, within, same_residue, same_chain };
enum class Keyword { protein, nucleic, water, ion, ligand, backbone, sidechain, hydrogen, hetatm };
enum class StringField { name, resname, chain, segid, element };
enum class NumberField { resid, index, serial, x, y, z, beta, occupancy, charge, mass, radius };
enum class Compare { lt, le, gt, ge, eq, ne };

struct Pattern { std::string text; bool glob = false; };
struct NumberTest {
  bool range = false;  // lo..hi inclusive, else compare against lo
  Compare op = Compare::eq;
  double lo = 0, hi = 0;
};

struct SelectionNode {
  NodeKind kind = NodeKind::all;
  Keyword keyword = Keyword::protein;
  StringField sfield = StringField::name;
  NumberField nfield = NumberField::resid;
  std::vector<Pattern> patterns;   // string_field: any matches
  std::vector<NumberTest> tests;   // number_field: any passes
  double distance = 0;             // within, Å
  std::unique_ptr<SelectionNode> a, b;  // children (not, within, same ... as: a only)
  // and / or: all operands of one chain, so "index 0 or index 1 or ..." with thousands of terms
  // (pasted lists) is a loop, not a tree thousands of levels deep that recursion walks.
  std::vector<std::unique_ptr<SelectionNode>> operands;
};

std::unique_ptr<SelectionNode> parse_selection(const std::string& text);  // selection_parse.cpp

}  // namespace tessera::mol::detail
