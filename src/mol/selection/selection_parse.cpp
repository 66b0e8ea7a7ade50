// Recursive-descent parser for the selection language; precedence: not > and > or.
#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>
#include <string>
#include <vector>

#include "selection_node.hpp"
#include "tessera/core/message.hpp"
#include "tessera/core/status.hpp"

namespace tessera::mol::detail {
namespace {

enum class Tok { word, number, quoted, lparen, rparen, cmp, end };

struct Token {
  Tok kind = Tok::end;
  std::string text;
  double number = 0;
  int column = 0;  // 1-based
};

[[noreturn]] void fail(int column, const std::string& what) {
  throw ParseError(SourceLocation{"selection", 1, column}, what);
}

// 1-based column of byte i counted in characters: UTF-8 continuation bytes do not start one.
int column_of(const std::string& s, std::size_t i) {
  int col = 1;
  for (std::size_t k = 0; k < i && k < s.size(); ++k) col += (static_cast<unsigned char>(s[k]) & 0xC0) != 0x80;
  return col;
}

bool word_char(char c) {
  return !std::isspace(static_cast<unsigned char>(c)) && c != '(' && c != ')' && c != '<' && c != '>' && c != '=' &&
         c != '!' && c != '&' && c != '|';
}

std::vector<Token> tokenize(const std::string& s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
    Token t;
    t.column = column_of(s, i);
    if (c == '(') { t.kind = Tok::lparen; t.text = "("; ++i; }
    else if (c == ')') { t.kind = Tok::rparen; t.text = ")"; ++i; }
    else if ((c == '&' || c == '|') && i + 1 < s.size() && s[i + 1] == c) {
      // VMD's C-style operators read as the words.
      t.kind = Tok::word;
      t.text = c == '&' ? "and" : "or";
      i += 2;
    } else if (c == '&' || c == '|') {
      fail(t.column, std::string("expected \"") + c + c + "\" (or \"" + (c == '&' ? "and" : "or") + "\"), got \"" + c + "\"");
    } else if (c == '!' && !(i + 1 < s.size() && s[i + 1] == '=')) {
      t.kind = Tok::word;
      t.text = "not";
      ++i;
    } else if (c == '<' || c == '>' || c == '=' || c == '!') {
      t.kind = Tok::cmp;
      const std::size_t len = (i + 1 < s.size() && s[i + 1] == '=') ? 2 : 1;
      t.text = s.substr(i, len);
      i += len;
      if (t.text == "=") t.text = "==";
    } else if (c == '"' || c == '\'') {
      std::size_t j = s.find(c, i + 1);
      if (j == std::string::npos) fail(t.column, "unterminated quoted string");
      t.kind = Tok::quoted;
      t.text = s.substr(i + 1, j - i - 1);
      i = j + 1;
    } else {
      std::size_t j = i;
      while (j < s.size() && word_char(s[j])) ++j;
      t.text = s.substr(i, j - i);
      double v = 0;
      auto r = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
      if (r.ec == std::errc() && r.ptr == t.text.data() + t.text.size()) { t.kind = Tok::number; t.number = v; }
      else t.kind = Tok::word;
      i = j;
    }
    out.push_back(std::move(t));
  }
  Token e;
  e.column = column_of(s, s.size());
  out.push_back(e);
  return out;
}

bool keyword_of(const std::string& w, Keyword& k) {
  static const std::pair<const char*, Keyword> table[] = {
      {"protein", Keyword::protein}, {"nucleic", Keyword::nucleic},     {"water", Keyword::water},
      {"waters", Keyword::water},    {"ion", Keyword::ion},             {"ions", Keyword::ion},
      {"ligand", Keyword::ligand},   {"backbone", Keyword::backbone},   {"sidechain", Keyword::sidechain},
      {"hydrogen", Keyword::hydrogen}, {"hetatm", Keyword::hetatm}};
  for (auto& [name, kw] : table)
    if (w == name) { k = kw; return true; }
  return false;
}

bool string_field_of(const std::string& w, StringField& f) {
  if (w == "name") f = StringField::name;
  else if (w == "resname") f = StringField::resname;
  else if (w == "chain") f = StringField::chain;
  else if (w == "segid" || w == "segname") f = StringField::segid;
  else if (w == "element") f = StringField::element;
  else return false;
  return true;
}

bool number_field_of(const std::string& w, NumberField& f) {
  static const std::pair<const char*, NumberField> table[] = {
      {"resid", NumberField::resid},   {"resnum", NumberField::resid}, {"index", NumberField::index},
      {"serial", NumberField::serial}, {"x", NumberField::x},          {"y", NumberField::y},
      {"z", NumberField::z},           {"beta", NumberField::beta},    {"occupancy", NumberField::occupancy},
      {"charge", NumberField::charge}, {"mass", NumberField::mass},    {"radius", NumberField::radius}};
  for (auto& [name, nf] : table)
    if (w == name) { f = nf; return true; }
  return false;
}

Compare compare_of(const std::string& t) {
  if (t == "<") return Compare::lt;
  if (t == "<=") return Compare::le;
  if (t == ">") return Compare::gt;
  if (t == ">=") return Compare::ge;
  if (t == "!=") return Compare::ne;
  return Compare::eq;
}

// Words of the language: never taken as a value of a field ("name CA resid 5" is not three
// names; quote one to match an atom of that name).
bool reserved(const std::string& w) {
  Keyword k;
  StringField sf;
  NumberField nf;
  return w == "and" || w == "or" || w == "not" || w == "of" || w == "as" || w == "within" || w == "same" ||
         w == "all" || w == "everything" || w == "none" || w == "nothing" || keyword_of(w, k) ||
         string_field_of(w, sf) || number_field_of(w, nf);
}

bool ends_values(const Token& t) {
  return t.kind == Tok::end || t.kind == Tok::rparen || t.kind == Tok::lparen || t.kind == Tok::cmp ||
         (t.kind == Tok::word && reserved(t.text));
}

class Parser {
 public:
  explicit Parser(const std::string& text) : toks_(tokenize(text)) {}

  std::unique_ptr<SelectionNode> parse() {
    if (peek().kind == Tok::end) fail(peek().column, "empty selection: expected a keyword, field or \"(\"");
    auto n = parse_or();
    if (peek().kind != Tok::end) {
      if (peek().kind == Tok::word && reserved(peek().text))
        fail(peek().column, "expected \"and\" or \"or\" before \"" + peek().text +
                                "\" (a keyword; quote it to use it as a value)");
      fail(peek().column, "expected \"and\", \"or\" or end of selection, got " + describe(peek()));
    }
    return n;
  }

 private:
  const Token& peek() const { return toks_[pos_]; }
  const Token& take() { return toks_[pos_ < toks_.size() - 1 ? pos_++ : pos_]; }
  bool word(const char* w) const { return peek().kind == Tok::word && peek().text == w; }
  void expect_word(const char* w, const char* after) {
    if (!word(w)) fail(peek().column, std::string("expected \"") + w + "\" after \"" + after + "\", got " + describe(peek()));
    take();
  }
  static std::string describe(const Token& t) {
    if (t.kind == Tok::end) return "end of selection";
    std::string out = "\"";
    out += shorten_for_message(t.text);
    out += "\"";
    return out;
  }

  static std::unique_ptr<SelectionNode> binary(NodeKind k, std::unique_ptr<SelectionNode> a, std::unique_ptr<SelectionNode> b) {
    auto n = std::make_unique<SelectionNode>();
    n->kind = k;
    n->a = std::move(a);
    n->b = std::move(b);
    return n;
  }

  // "a op b op c ..." as one n-ary node (a lone operand stays itself).
  template <class Operand>
  std::unique_ptr<SelectionNode> chain(NodeKind kind, const char* op, Operand operand) {
    auto first = (this->*operand)();
    if (!word(op)) return first;
    auto n = std::make_unique<SelectionNode>();
    n->kind = kind;
    n->operands.push_back(std::move(first));
    while (word(op)) { take(); n->operands.push_back((this->*operand)()); }
    return n;
  }
  std::unique_ptr<SelectionNode> parse_or() { return chain(NodeKind::op_or, "or", &Parser::parse_and); }
  std::unique_ptr<SelectionNode> parse_and() { return chain(NodeKind::op_and, "and", &Parser::parse_not); }
  std::unique_ptr<SelectionNode> parse_not() {
    // Nesting is bounded so that a hostile string cannot exhaust the stack.
    if (++depth_ > kMaxDepth) fail(peek().column, "selection nested deeper than " + std::to_string(kMaxDepth) + " levels");
    std::unique_ptr<SelectionNode> n;
    if (word("not")) { take(); n = binary(NodeKind::op_not, parse_not(), nullptr); }
    else n = parse_primary();
    --depth_;
    return n;
  }

  std::unique_ptr<SelectionNode> parse_primary() {
    const Token& t = peek();
    auto n = std::make_unique<SelectionNode>();
    if (t.kind == Tok::lparen) {
      take();
      auto inner = parse_or();
      if (peek().kind != Tok::rparen) fail(peek().column, "expected \")\" to close \"(\" at column " + std::to_string(t.column) + ", got " + describe(peek()));
      take();
      return inner;
    }
    if (t.kind != Tok::word) fail(t.column, "expected a keyword, field or \"(\", got " + describe(t));
    const std::string w = t.text;
    const int col = t.column;
    take();
    if (w == "all" || w == "everything") { n->kind = NodeKind::all; return n; }
    if (w == "none" || w == "nothing") { n->kind = NodeKind::none; return n; }
    if (keyword_of(w, n->keyword)) { n->kind = NodeKind::keyword; return n; }
    if (w == "within") {
      if (peek().kind != Tok::number) fail(peek().column, "expected a distance in Å after \"within\", got " + describe(peek()));
      const int dcol = peek().column;
      n->distance = take().number;
      if (!(n->distance >= 0) || !(n->distance <= kMaxDistance))
        fail(dcol, "\"within\" distance must be between 0 and 1e6 Å, got " + describe(toks_[pos_ - 1]));
      expect_word("of", "within D");
      n->kind = NodeKind::within;
      n->a = parse_not();
      return n;
    }
    if (w == "same") {
      if (word("residue")) n->kind = NodeKind::same_residue;
      else if (word("chain")) n->kind = NodeKind::same_chain;
      else fail(peek().column, "expected \"residue\" or \"chain\" after \"same\", got " + describe(peek()));
      take();
      expect_word("as", "same residue");
      n->a = parse_not();
      return n;
    }
    if (string_field_of(w, n->sfield)) {
      n->kind = NodeKind::string_field;
      while (!ends_values(peek())) {
        const Token& v = take();
        Pattern p;
        p.text = v.text;
        p.glob = v.kind == Tok::word && v.text.find_first_of("*?") != std::string::npos;
        n->patterns.push_back(std::move(p));
      }
      if (n->patterns.empty()) fail(peek().column, "expected one or more values after \"" + w + "\", got " + describe(peek()));
      return n;
    }
    if (number_field_of(w, n->nfield)) {
      n->kind = NodeKind::number_field;
      if (peek().kind == Tok::cmp) {
        NumberTest nt;
        nt.op = compare_of(take().text);
        if (peek().kind != Tok::number) fail(peek().column, "expected a number after the comparison, got " + describe(peek()));
        nt.lo = take().number;
        n->tests.push_back(nt);
        return n;
      }
      while (!ends_values(peek())) {
        if (peek().kind != Tok::number) fail(peek().column, "expected a number for \"" + w + "\", got " + describe(peek()));
        NumberTest nt;
        nt.lo = take().number;
        if (word("to") || word(":")) {
          take();
          if (peek().kind != Tok::number) fail(peek().column, "expected a number after \"to\", got " + describe(peek()));
          nt.range = true;
          nt.hi = take().number;
        }
        n->tests.push_back(nt);
      }
      if (n->tests.empty()) fail(peek().column, "expected a number or comparison after \"" + w + "\", got " + describe(peek()));
      return n;
    }
    fail(col, "unknown keyword or field \"" + shorten_for_message(w) + "\"");
  }

  static constexpr int kMaxDepth = 256;
  static constexpr double kMaxDistance = 1e6;  // Å; a float grid radius stays exact enough below it
  std::vector<Token> toks_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

std::unique_ptr<SelectionNode> parse_selection(const std::string& text) { return Parser(text).parse(); }

}  // namespace tessera::mol::detail
