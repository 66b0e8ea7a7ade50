// Checks every deck reader shares: repeated ids (both places named) and non-finite coordinates.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "formats.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io::fe_detail {

NodeIndexById::NodeIndexById(const fe::FeModel& model) : ids_(model.node_count()) {
  for (std::size_t i = 0; i < ids_.size(); ++i) ids_[i] = {model.node_id(i), std::int32_t(i)};
  std::sort(ids_.begin(), ids_.end());
}

std::vector<std::pair<std::size_t, std::size_t>> find_duplicate_ids(const std::vector<IdPlace>& places) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  if (places.size() < 2) return out;
  std::int64_t lo = places[0].id, hi = places[0].id;
  for (const auto& p : places) { lo = std::min(lo, p.id); hi = std::max(hi, p.id); }
  if (lo >= 0 && hi <= std::int64_t(4 * places.size() + 1000000)) {
    // Compact ids (the usual case): one table, no sort.
    std::vector<std::int32_t> first(std::size_t(hi) + 1, -1);
    for (std::size_t i = 0; i < places.size(); ++i) {
      auto& f = first[std::size_t(places[i].id)];
      if (f < 0) f = std::int32_t(i);
      else out.push_back({std::size_t(f), i});
    }
    return out;
  }
  std::vector<std::uint32_t> order(places.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = std::uint32_t(i);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return places[a].id != places[b].id ? places[a].id < places[b].id : a < b;
  });
  for (std::size_t k = 1; k < order.size(); ++k) {
    std::size_t j = k;
    while (j < order.size() && places[order[j]].id == places[order[k - 1]].id) {
      out.push_back({order[k - 1], order[j]});
      ++j;
    }
    if (j > k) k = j - 1;
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  return out;
}

bool is_nonfinite_number(std::string_view s) {
  s = trim(s);
  if (s.empty() || s.size() > 400) return false;
  std::string t(s);
  for (char& c : t)
    if (c == 'D' || c == 'd') c = 'e';
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && !std::isfinite(v);  // nan, inf, and overflow (HUGE_VAL)
}

double nonfinite_coordinate(const DeckText& deck, ReadContext& ctx, const char* at, const std::string& node, const char* axis,
                            std::string_view field) {
  if (!ctx.params.drop_nonfinite)
    deck.fail(at, node + ": " + axis + " is not a finite number, got \"" + shorten_for_message(trim(field)) +
                      "\" (--drop-nonfinite drops such nodes)");
  ctx.nonfinite = true;
  return std::nan("");
}

bool printable_ascii(std::string_view s) {
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\t' && c != '\r') || c >= 0x7f) return false;
  }
  return true;
}

}  // namespace tessera::io::fe_detail
