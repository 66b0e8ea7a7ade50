#pragma once
// W1000 relaxed in-process with the default parameters and written to a scratch folder, for the
// goldens that show a relaxation (relax_golden_test.cpp): both models are kept for the tests' own
// measurements, and sessions are written beside the deck naming it by file name.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "tessera/fe/relax/relax.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

namespace tessera::test {

struct RelaxedDeck {
  std::filesystem::path dir, deck;   // deck = dir / "w1000_relaxed.dat"
  fe::FeModel original, relaxed;
  double max_displacement = 0;       // as relax reported it
};

inline const std::filesystem::path& w1000_deck() {
  static const auto p = shared_data("fe/pynastran__W1000BOstat.dat");
  return p;
}

inline RelaxedDeck relax_w1000(const std::filesystem::path& dir) {
  RelaxedDeck r;
  r.dir = dir;
  r.deck = dir / "w1000_relaxed.dat";
  r.original = io::read_fe_model(w1000_deck());
  const fe::RelaxResult result = fe::relax(r.original);
  EXPECT_TRUE(result.status.ok()) << result.status.message;
  EXPECT_GT(result.nodes_moved_count, 0);
  r.max_displacement = result.max_displacement;
  r.relaxed = r.original;
  r.relaxed.apply_node_moves(result.nodes, result.positions);
  io::write_fe_model(r.relaxed, r.deck);
  r.relaxed = io::read_fe_model(r.deck);  // what the session will read
  return r;
}

/// A copy of `session` (a tests/sessions file) whose first FE document is `deck`, written to `out`.
inline nlohmann::json write_session_for(const std::filesystem::path& session, const std::filesystem::path& deck,
                                        const std::filesystem::path& out) {
  nlohmann::json s = nlohmann::json::parse(io::read_file(session));
  s["fe"]["documents"][0]["path"] = std::filesystem::relative(deck, out.parent_path()).string();
  io::write_file_atomic(out, s.dump(2));
  return s;
}

}  // namespace tessera::test
