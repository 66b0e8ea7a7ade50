// Frame blocks + stitch = one pass: synthetic trajectories split at every possible border into 1..5
// blocks (a molecule inside across a border, one crossing the periodic wall at a border, extensions
// and persist across borders), TEM-1 split at every single border and into 3..5 blocks; the byte
// codec; stitches that cannot be right are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <algorithm>
#include <functional>

#include "run_command.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/solvent/pathline_block_codec.hpp"
#include "tessera/mol/solvent/pathline_blocks.hpp"
#include "tessera/mol/structure/molecule_builder.hpp"

namespace tessera::mol {
namespace {

constexpr std::size_t kFrames = 24;

// In a 20 Å cube, four waters, ROI = spheres of 2.6 Å at the four centres below:
// W0 walks x = f mod 20 at y = z = 10 (inside frames 8-12 at (10,10,10));
// W1 walks x = (15 + f) mod 20 at y = z = 3, crossing the wall at frame 5 (inside 2-7 at (19.5,3,3));
// W2 is at (10,15,15) in frames 2-3, 6-10, 14-15 and 19, else at (14,15,15) (re-entries, persist);
// W3 sits on the wall at (0.2,16,16), x alternating 19.6 / 0.8: inside throughout, unwrapped
// across the wall every frame (open at both ends of every inner block).
glm::vec3 oxygen(int w, std::size_t f) {
  const float t = float(f);
  switch (w) {
    case 0: return {std::fmod(t, 20.0f), 10, 10};
    case 1: return {std::fmod(15.0f + t, 20.0f), 3, 3};
    case 2: {
      const bool in = (f >= 2 && f <= 3) || (f >= 6 && f <= 10) || (f >= 14 && f <= 15) || f == 19;
      return {in ? 10.0f : 14.0f, 15, 15};
    }
    default: return {f % 2 == 0 ? 19.6f : 0.8f, 16, 16};
  }
}

Molecule make_molecule() {
  MoleculeBuilder b;
  b.add_atom({.position = {10, 10, 13}, .name = "CA", .resname = "ALA", .chain = "A", .resid = 1});
  for (int w = 0; w < 4; ++w)
    for (const char* n : {"OW", "HW1", "HW2"}) b.add_atom({.position = oxygen(w, 0), .name = n, .resname = "HOH", .chain = "W", .resid = 2 + w});
  return b.finish();
}

const Roi& roi() {
  static const Roi r = Roi::points({{10, 10, 10}, {19.5, 3, 3}, {10, 15, 15}, {0.2, 16, 16}}, 2.6);
  return r;
}

class Synthetic final : public TrajectoryReader {
 public:
  std::size_t frame_count() const override { return kFrames; }
  std::size_t atom_count() const override { return 13; }
  const char* format() const override { return "test"; }
  void read_frame(std::size_t i, Frame& out) override {
    if (i == broken_) throw Error(StatusCode::parse_error, std::string("synthetic: frame ").append(std::to_string(i)).append(" truncated"));
    out.index = i;
    out.time_ps = 2.0 + 0.5 * double(i);
    out.box.present = true;
    out.box.lengths = {20.f, 20.f, 20.f};
    out.positions.assign(1, glm::vec3(10, 10, 13));
    for (int w = 0; w < 4; ++w) {
      const glm::vec3 o = oxygen(w, i);
      out.positions.insert(out.positions.end(), {o, o + glm::vec3(0.8f, 0, 0), o + glm::vec3(0, 0.6f, 0.6f)});
    }
  }
  std::size_t broken_ = 1000;
};

// Every frame decoded once and held: the TEM-1 splits re-read it many times.
class InMemory final : public TrajectoryReader {
 public:
  explicit InMemory(TrajectoryReader& r) : atoms_(r.atom_count()) {
    frames_.resize(r.frame_count());
    for (std::size_t i = 0; i < frames_.size(); ++i) r.read_frame(i, frames_[i]);
  }
  std::size_t frame_count() const override { return frames_.size(); }
  std::size_t atom_count() const override { return atoms_; }
  const char* format() const override { return "memory"; }
  void read_frame(std::size_t i, Frame& out) override { out = frames_.at(i); }

 private:
  std::size_t atoms_;
  std::vector<Frame> frames_;
};

PathlineResult in_blocks(const Molecule& mol, TrajectoryReader& r, const Roi& region, const PathlineParams& p,
                         const std::vector<FrameBlock>& blocks, bool through_bytes = false) {
  std::vector<PathlineBlock> parts;
  for (const FrameBlock& b : blocks) {
    PathlineBlock part = track_pathline_block(mol, r, region, p, b);
    parts.push_back(through_bytes ? decode_block(encode_block(part)) : std::move(part));
  }
  return stitch_blocks(mol, p, std::move(parts));
}

// The stitched result is the one-pass result: every count, visit and position (bit for bit:
// the unwrapping shifts are exact, docs/pathlines_mpi.md; 1e-4 Å is what the issue asks).
void expect_same(const PathlineResult& one, const PathlineResult& split, const std::string& where) {
  ASSERT_TRUE(split.status.ok()) << where << ": " << split.status.message;
  EXPECT_EQ(split.frames, one.frames) << where;
  EXPECT_EQ(split.frame_dt_ps, one.frame_dt_ps) << where;
  EXPECT_EQ(split.path_count, one.path_count) << where;
  EXPECT_EQ(split.entries, one.entries) << where;
  EXPECT_EQ(split.exits, one.exits) << where;
  EXPECT_EQ(split.mean_residence_ps, one.mean_residence_ps) << where;
  EXPECT_EQ(split.warnings, one.warnings) << where;
  ASSERT_EQ(split.molecules.size(), one.molecules.size()) << where;
  for (std::size_t m = 0; m < one.molecules.size(); ++m) {
    const SolventPath &a = one.molecules[m], &b = split.molecules[m];
    ASSERT_EQ(b.resid, a.resid) << where;
    ASSERT_EQ(b.visits.size(), a.visits.size()) << where << " resid " << a.resid;
    EXPECT_EQ(b.path_length_angstrom, a.path_length_angstrom) << where << " resid " << a.resid;
    for (std::size_t v = 0; v < a.visits.size(); ++v) {
      const Pathline &x = a.visits[v], &y = b.visits[v];
      ASSERT_EQ(y.first_frame, x.first_frame) << where << " resid " << a.resid;
      ASSERT_EQ(y.last_frame, x.last_frame) << where << " resid " << a.resid;
      ASSERT_EQ(y.path_first_frame, x.path_first_frame) << where << " resid " << a.resid;
      ASSERT_EQ(y.positions.size(), x.positions.size()) << where << " resid " << a.resid;
      for (std::size_t k = 0; k < x.positions.size(); ++k) {
        ASSERT_LE(glm::length(glm::dvec3(y.positions[k]) - glm::dvec3(x.positions[k])), 1e-4) << where << " resid " << a.resid;
        ASSERT_EQ(y.positions[k], x.positions[k]) << where << " resid " << a.resid << " point " << k;
      }
    }
  }
}

// Every way of cutting [0, n) into `count` non-empty blocks.
void for_each_split(std::size_t n, std::size_t count, const std::function<void(const std::vector<FrameBlock>&)>& f) {
  std::vector<std::size_t> cuts;
  std::function<void(std::size_t)> rec = [&](std::size_t from) {
    if (cuts.size() + 1 == count) {
      std::vector<FrameBlock> blocks;
      std::size_t at = 0;
      for (std::size_t c : cuts) blocks.push_back({at, c}), at = c;
      blocks.push_back({at, n});
      f(blocks);
      return;
    }
    for (std::size_t c = from; c < n; ++c) {
      cuts.push_back(c);
      rec(c + 1);
      cuts.pop_back();
    }
  };
  rec(1);
}

std::string describe(const std::vector<FrameBlock>& blocks) {
  std::string s;
  for (const FrameBlock& b : blocks) s.append("[").append(std::to_string(b.begin)).append(",").append(std::to_string(b.end)).append(")");
  return s;
}

const PathlineParams kSyntheticParams[] = {
    {},                                      // no extension: unwrapping starts at each entry
    {.extend_frames = 2},                    // extension across borders, W1's before-extension over the wall
    {.persist = 3, .extend_frames = 3},      // persist decided after the join
    {.extend_angstrom = 1.5},                // Å budget, at most extend_max_frames
    {.persist = 2, .extend_angstrom = 2.5, .extend_max_frames = 4},
};

TEST(PathlineBlocks, SyntheticSplitAtEveryBorderIntoOneToFiveBlocksEqualsOnePass) {
  const Molecule mol = make_molecule();
  Synthetic r;
  for (const PathlineParams& p : kSyntheticParams) {
    const PathlineResult one = extract_pathlines(mol, r, roi(), p);
    ASSERT_TRUE(one.status.ok()) << one.status.message;
    // The scenario is what it claims: W1 comes back at 22-23, W2 has four visits (1, 2, 2, 5 frames long).
    ASSERT_EQ(one.molecule_count, 4u);
    ASSERT_EQ(one.path_count, p.persist == 1 ? 8u : p.persist == 2 ? 7u : 4u);
    std::size_t splits = 0;
    for (std::size_t count = 1; count <= 5; ++count)
      for_each_split(kFrames, count, [&](const std::vector<FrameBlock>& blocks) {
        ++splits;
        expect_same(one, in_blocks(mol, r, roi(), p, blocks, splits % 7 == 0),
                    std::string("persist ").append(std::to_string(p.persist)).append(" extend ").append(std::to_string(p.extend_frames))
                        .append("/").append(std::to_string(p.extend_angstrom)).append(" blocks ").append(describe(blocks)));
      });
    EXPECT_EQ(splits, 1u + 23u + 253u + 1771u + 8855u);
  }
}

TEST(PathlineBlocks, VisitInsideAcrossEveryBorderIsOneVisitWithAContinuousPath) {
  const Molecule mol = make_molecule();
  Synthetic r;
  const PathlineParams p{.extend_frames = 2};
  const PathlineResult split = in_blocks(mol, r, roi(), p, split_frames(kFrames, 5));
  ASSERT_TRUE(split.status.ok()) << split.status.message;
  const SolventPath& w3 = split.molecules.at(3);
  ASSERT_EQ(w3.resid, 5);
  ASSERT_EQ(w3.visits.size(), 1u);
  EXPECT_EQ(w3.visits[0].first_frame, 0u);
  EXPECT_EQ(w3.visits[0].last_frame, kFrames - 1);
  // Unwrapped across the wall every frame: 19.6, 20.8, 19.6, ... never a 18.8 Å jump at a border.
  for (std::size_t k = 0; k < kFrames; ++k) EXPECT_NEAR(w3.visits[0].positions[k].x, k % 2 == 0 ? 19.6 : 20.8, 1e-5) << k;
  const SolventPath& w1 = split.molecules.at(1);  // crosses the wall at frame 5, inside the block [5, 10)
  ASSERT_EQ(w1.visits.size(), 2u);
  EXPECT_EQ(w1.visits[0].first_frame, 2u);
  EXPECT_EQ(w1.visits[0].last_frame, 7u);
  EXPECT_EQ(w1.visits[0].path_first_frame, 0u);
  for (std::size_t k = 0; k < w1.visits[0].positions.size(); ++k) EXPECT_NEAR(w1.visits[0].positions[k].x, 15.0 + double(k), 1e-5) << k;
}

TEST(PathlineBlocks, Tem1SplitAtEveryBorderAndIntoThreeToFiveBlocksEqualsOnePass) {
  const auto top = test::shared_data("mol/traj/tem1/tem1_water.pqr"), xtc = test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc");
  if (!std::filesystem::exists(xtc)) GTEST_SKIP() << "no TEM-1 trajectory";
  io::StructureReadParams sp;
  sp.detect_bonds = false;
  sp.compute_secondary = false;
  const Molecule mol = io::read_structure(top, sp);
  auto file = io::open_trajectory(xtc, mol.atom_count());
  InMemory r(*file);
  ASSERT_EQ(r.frame_count(), 200u);
  const Roi sphere = Roi::sphere({61.060005, 61.140003, 32.25}, 8);  // Ser70 OG at frame 0
  const Roi selection = Roi::selection("within 8 of (resid 45 and name OG)");
  // Every border of 200 frames is 199 whole passes: they track the waters that start within 20 Å
  // of the site (every molecule that visits in these 40 ps, checked against all 8,512 below).
  const std::string near = "water and within 20 of (resid 45 and name OG)";
  // The selection ROI is evaluated on every frame's atoms (most of this test's time): fewer splits.
  struct Case { const Roi* roi; PathlineParams params; std::size_t border_step, max_blocks; };
  for (const Case& c : {Case{&sphere, {.solvent = near}, 1, 5}, Case{&sphere, {.persist = 3, .extend_frames = 5, .solvent = near}, 1, 5},
                        Case{&selection, {.extend_angstrom = 3.0, .extend_max_frames = 8, .solvent = near}, 66, 3}}) {
    const PathlineResult one = extract_pathlines(mol, r, *c.roi, c.params);
    ASSERT_TRUE(one.status.ok()) << one.status.message;
    ASSERT_GT(one.path_count, 20u);
    for (std::size_t cut = 1; cut < 200; cut += c.border_step)
      expect_same(one, in_blocks(mol, r, *c.roi, c.params, {{0, cut}, {cut, 200}}), std::string("border ").append(std::to_string(cut)));
    for (std::size_t count = 3; count <= c.max_blocks; ++count)
      expect_same(one, in_blocks(mol, r, *c.roi, c.params, split_frames(200, count), true), std::to_string(count).append(" blocks"));
    expect_same(one, in_blocks(mol, r, *c.roi, c.params, {{0, 1}, {1, 2}, {2, 99}, {99, 100}, {100, 200}}), "uneven blocks");
  }
  // All 8,512 waters: the same visits as the near ones, and blocks still equal one pass.
  const PathlineParams all{.persist = 3, .extend_frames = 5};
  const PathlineResult one = extract_pathlines(mol, r, sphere, all);
  const PathlineResult near_one = extract_pathlines(mol, r, sphere, {.persist = 3, .extend_frames = 5, .solvent = near});
  EXPECT_EQ(one.solvent_molecules, 8512u);
  EXPECT_LT(near_one.solvent_molecules, 2000u);
  EXPECT_EQ(one.path_count, near_one.path_count);
  EXPECT_EQ(one.molecule_count, near_one.molecule_count);
  expect_same(one, in_blocks(mol, r, sphere, all, split_frames(200, 3), true), "all waters, 3 blocks");
}

TEST(PathlineBlocks, ABlockDropsItsWholeShortVisitsAndKeepsOpenParts) {
  const Molecule mol = make_molecule();
  Synthetic r;
  // Whole trajectory, persist 3: W1's 22-23 and W2's 2-3, 14-15, 19 are gone before the stitch.
  const PathlineBlock all = track_pathline_block(mol, r, roi(), {.persist = 3}, {0, kFrames});
  EXPECT_EQ(all.visits.size(), 4u);
  // Persist 30 is longer than anything: only the parts open at a border remain (their length is
  // the stitch's to judge) in [10, 20): W0 (8-12) and W2 (6-10) at its start, W2 (19) at its end,
  // W3 at both; W2's whole 14-15 is dropped.
  const PathlineBlock mid = track_pathline_block(mol, r, roi(), {.persist = 30}, {10, 20});
  ASSERT_EQ(mid.visits.size(), 4u);
  std::size_t starts = 0, ends = 0;
  for (const PartialVisit& v : mid.visits) {
    EXPECT_TRUE(v.open_start || v.open_end) << v.molecule << " " << v.first_frame;
    starts += v.open_start, ends += v.open_end;
  }
  EXPECT_EQ(starts, 3u);
  EXPECT_EQ(ends, 2u);
}

TEST(PathlineBlocks, SplitFramesCoversTheTrajectoryEvenly) {
  EXPECT_EQ(split_frames(10, 3), (std::vector<FrameBlock>{{0, 4}, {4, 7}, {7, 10}}));
  EXPECT_EQ(split_frames(2, 3), (std::vector<FrameBlock>{{0, 1}, {1, 2}, {2, 2}}));
  EXPECT_EQ(split_frames(5, 0), (std::vector<FrameBlock>{{0, 5}}));
  // Overlap: max(1, L) frames before, L after, clamped.
  EXPECT_EQ(block_reads({10, 20}, 100, {}), (FrameBlock{9, 20}));
  EXPECT_EQ(block_reads({10, 20}, 100, {.extend_frames = 4}), (FrameBlock{6, 24}));
  EXPECT_EQ(block_reads({2, 98}, 100, {.extend_angstrom = 1.0, .extend_max_frames = 5}), (FrameBlock{0, 100}));
}

TEST(PathlineBlocks, EmptyBlocksFromMoreRanksThanFramesAreIgnored) {
  const Molecule mol = make_molecule();
  Synthetic r;
  const PathlineResult one = extract_pathlines(mol, r, roi(), {.extend_frames = 2});
  std::vector<FrameBlock> blocks = split_frames(kFrames, 30);
  expect_same(one, in_blocks(mol, r, roi(), {.extend_frames = 2}, blocks, true), "30 blocks, 6 empty");
}

TEST(PathlineBlocks, CodecRoundTripsAndRefusesDamagedBuffers) {
  const Molecule mol = make_molecule();
  Synthetic r;
  const PathlineBlock b = track_pathline_block(mol, r, roi(), {.extend_frames = 2}, {3, 12});
  ASSERT_TRUE(b.status.ok());
  ASSERT_FALSE(b.handoff.empty());
  const std::string bytes = encode_block(b);
  const PathlineBlock c = decode_block(bytes);
  EXPECT_EQ(c.block, b.block);
  EXPECT_EQ(c.frames_end, b.frames_end);
  EXPECT_EQ(c.next_start, b.next_start);
  EXPECT_EQ(c.time1_ps, b.time1_ps);
  EXPECT_TRUE(std::isnan(c.time0_ps)) << "frame 0 is not read by this block";
  EXPECT_EQ(c.handoff, b.handoff);
  ASSERT_EQ(c.visits.size(), b.visits.size());
  for (std::size_t k = 0; k < b.visits.size(); ++k) {
    EXPECT_EQ(c.visits[k].positions, b.visits[k].positions);
    EXPECT_EQ(c.visits[k].open_start, b.visits[k].open_start);
    EXPECT_EQ(c.visits[k].open_end, b.visits[k].open_end);
    EXPECT_EQ(c.visits[k].anchor, b.visits[k].anchor);
  }
  EXPECT_EQ(encode_block(c), bytes);
  auto refused = [](std::string_view data) {
    try {
      decode_block(data);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), StatusCode::invalid_input);
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refused(bytes.substr(0, 30)).find("truncated at byte 28"), std::string::npos) << refused(bytes.substr(0, 30));
  EXPECT_NE(refused(bytes.substr(0, bytes.size() - 3)).find("beyond the buffer at byte"), std::string::npos);
  EXPECT_NE(refused("XXXX").find("no TPB1 header"), std::string::npos);
  EXPECT_NE(refused(bytes + "z").find("trailing bytes"), std::string::npos);
  std::string huge = bytes;
  huge.replace(huge.size() - 8 * 3 * b.visits.back().positions.size() - 8, 8, std::string(8, '\x7f'));
  EXPECT_NE(refused(huge).find("beyond the buffer"), std::string::npos);
}

TEST(PathlineBlocks, StitchRefusesGapsAndMissingHandOffs) {
  const Molecule mol = make_molecule();
  Synthetic r;
  const PathlineParams p{.extend_frames = 2};
  auto stitched = [&](std::vector<FrameBlock> blocks) { return in_blocks(mol, r, roi(), p, blocks); };
  const PathlineResult gap = stitched({{0, 8}, {10, 24}});
  EXPECT_EQ(gap.status.code, StatusCode::invalid_input);
  EXPECT_NE(gap.status.message.find("frames [8, 10) are in no block"), std::string::npos) << gap.status.message;
  const PathlineResult overlap = stitched({{0, 12}, {10, 24}});
  EXPECT_NE(overlap.status.message.find("overlap at frame 10"), std::string::npos) << overlap.status.message;
  const PathlineResult tail = stitched({{0, 12}});
  EXPECT_NE(tail.status.message.find("frames [12, 24) are in no block"), std::string::npos) << tail.status.message;
  // W3 is inside at the border: its continuation without the block before it cannot be joined.
  std::vector<PathlineBlock> second;
  second.push_back(track_pathline_block(mol, r, roi(), {}, {0, 12}));
  second.push_back(track_pathline_block(mol, r, roi(), {}, {12, 24}));
  second[0].visits.erase(std::remove_if(second[0].visits.begin(), second[0].visits.end(), [](const PartialVisit& v) { return v.open_end; }),
                         second[0].visits.end());
  const PathlineResult orphan = stitch_blocks(mol, {}, std::move(second));
  EXPECT_NE(orphan.status.message.find("did not hand on"), std::string::npos) << orphan.status.message;
}

TEST(PathlineBlocks, AFailedReadInOneBlockEndsTheResultThere) {
  const Molecule mol = make_molecule();
  Synthetic r;
  r.broken_ = 15;
  const PathlineResult one = extract_pathlines(mol, r, roi(), {});
  const PathlineResult split = in_blocks(mol, r, roi(), {}, split_frames(kFrames, 3));
  EXPECT_EQ(split.status.code, StatusCode::parse_error);
  EXPECT_EQ(split.status.message, one.status.message);
  EXPECT_NE(split.status.message.find("paths up to frame 14"), std::string::npos) << split.status.message;
  EXPECT_EQ(split.frames, 15u);
  EXPECT_EQ(split.path_count, one.path_count);
  EXPECT_EQ(split.exits, one.exits);
}

}  // namespace
}  // namespace tessera::mol
