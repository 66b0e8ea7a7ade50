// Solvent pathlines on synthetic in-memory trajectories with known paths: entry/exit frames,
// periodic unwrapping, persistence, extension, every ROI kind, damaged and inconsistent input.
#include <gtest/gtest.h>

#include "tessera/io/atomic_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tessera/mol/solvent/pathlines.hpp"
#include "tessera/mol/solvent/roi.hpp"
#include "tessera/mol/structure/molecule_builder.hpp"

namespace tessera::mol {
namespace {

// resid 1: one protein atom at (10,10,13). resid 2 (A): walks x = f along y = z = 10.
// resid 3 (B): x = (15 + f) mod 20 at y = z = 3, crossing the wall of the 20 Å cell at frame 5.
// resid 4 (C): at (10,15,15) in frames 2-3 and 6-10, else at (14,15,15).
glm::vec3 path_oxygen(int water, std::size_t f) {
  const float t = float(f);
  switch (water) {
    case 0: return {t, 10, 10};
    case 1: return {std::fmod(15.0f + t, 20.0f), 3, 3};
    default: {
      const bool in = (f >= 2 && f <= 3) || (f >= 6 && f <= 10);
      return {in ? 10.0f : 14.0f, 15, 15};
    }
  }
}

Molecule make_path_molecule(bool with_water = true) {
  MoleculeBuilder b;
  // Records built in one aggregate initialisation (GCC 12 warns falsely, -Wrestrict, on assigning
  // short strings into a default-constructed one).
  b.add_atom({.position = {10, 10, 13}, .name = "CA", .resname = "ALA", .chain = "A", .resid = 1});
  if (with_water)
    for (int w = 0; w < 3; ++w)
      for (const char* n : {"OW", "HW1", "HW2"}) b.add_atom({.position = path_oxygen(w, 0), .name = n, .resname = "HOH", .chain = "W", .resid = 2 + w});
  return b.finish();
}

class SyntheticReader final : public TrajectoryReader {
 public:
  explicit SyntheticReader(std::size_t atoms = 10) : atoms_(atoms) {}
  std::size_t frame_count() const override { return 20; }
  std::size_t atom_count() const override { return atoms_; }
  const char* format() const override { return "test"; }
  void read_frame(std::size_t i, Frame& out) override {
    if (i == broken_) throw Error(StatusCode::parse_error, std::string("synthetic: frame ").append(std::to_string(i)).append(" at byte 999: truncated"));
    out.index = i;
    out.time_ps = 0.5 * double(i);
    out.box.present = true;
    out.box.lengths = {20.f, 20.f, 20.f};
    out.positions.assign(1, glm::vec3(10, 10, 13));
    for (int w = 0; w < 3 && out.positions.size() < atoms_; ++w) {
      const glm::vec3 o = path_oxygen(w, i);
      out.positions.push_back(o);
      out.positions.push_back(o + glm::vec3(0.8f, 0, 0));
      out.positions.push_back(o + glm::vec3(0, 0.6f, 0.6f));
    }
    out.positions.resize(atoms_);
    if (i == short_frame_) out.positions.pop_back();
  }
  std::size_t atoms_;
  std::size_t broken_ = 1000, short_frame_ = 1000;
};

const SolventPath* find(const PathlineResult& r, int resid) {
  for (const auto& m : r.molecules)
    if (m.resid == resid) return &m;
  return nullptr;
}

using Visits = std::vector<std::pair<std::size_t, std::size_t>>;
Visits visits(const SolventPath* m) {
  Visits v;
  if (m)
    for (const auto& p : m->visits) v.emplace_back(p.first_frame, p.last_frame);
  return v;
}

TEST(Pathlines, WaterPassingThroughASphereHasExactEntryAndExit) {
  const Molecule mol = make_path_molecule();
  SyntheticReader r;
  const PathlineResult res = extract_pathlines(mol, r, Roi::sphere({10, 10, 10}, 2.6));
  ASSERT_TRUE(res.status.ok()) << res.status.message;
  EXPECT_EQ(res.frames, 20u);
  EXPECT_EQ(res.solvent_molecules, 3u);
  ASSERT_EQ(res.molecule_count, 1u);
  const SolventPath* a = find(res, 2);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->resname, "HOH");
  EXPECT_EQ(visits(a), (Visits{{8, 12}}));
  EXPECT_EQ(res.path_count, 1u);
  EXPECT_EQ(res.entries, 1u);
  EXPECT_EQ(res.exits, 1u);
  EXPECT_NEAR(res.frame_dt_ps, 0.5, 1e-12);
  EXPECT_NEAR(res.mean_residence_ps, 2.5, 1e-12);  // 5 frames × 0.5 ps
  EXPECT_NEAR(a->residence_ps, 2.5, 1e-12);
  EXPECT_NEAR(a->path_length_angstrom, 4.0, 1e-5);
  ASSERT_EQ(a->visits[0].positions.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(a->visits[0].positions[k].x, 8.0 + double(k), 1e-6);
  EXPECT_TRUE(res.warnings.empty());
}

TEST(Pathlines, PeriodicCrossingIsOneVisitWithAContinuousPath) {
  const Molecule mol = make_path_molecule();
  SyntheticReader r;
  // Centre at x = 19.5: B is inside for x = 17, 18, 19 and (through the wall) 0, 1, 2.
  const PathlineResult res = extract_pathlines(mol, r, Roi::sphere({19.5, 3, 3}, 2.6));
  ASSERT_TRUE(res.status.ok()) << res.status.message;
  const SolventPath* b = find(res, 3);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(visits(b), (Visits{{2, 7}}));
  const auto& p = b->visits[0].positions;
  ASSERT_EQ(p.size(), 6u);
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_NEAR(p[k].x, 17.0 + double(k), 1e-5) << k;  // 17..22, unwrapped
  EXPECT_NEAR(b->path_length_angstrom, 5.0, 1e-5);
}

TEST(Pathlines, ExtendedPathStaysUnwrappedAcrossTheWall) {
  const Molecule mol = make_path_molecule();
  SyntheticReader r;
  // With an extension every molecule is unwrapped each frame (the look-back ring).
  const PathlineResult res = extract_pathlines(mol, r, Roi::sphere({19.5, 3, 3}, 2.6), {.extend_frames = 2});
  ASSERT_TRUE(res.status.ok()) << res.status.message;
  const Pathline& v = find(res, 3)->visits.at(0);
  EXPECT_EQ(v.first_frame, 2u);
  EXPECT_EQ(v.last_frame, 7u);
  EXPECT_EQ(v.path_first_frame, 0u);
  ASSERT_EQ(v.positions.size(), 10u);  // frames 0-9: x = 15 ... 24
  for (std::size_t k = 0; k < v.positions.size(); ++k) EXPECT_NEAR(v.positions[k].x, 15.0 + double(k), 1e-5) << k;
  EXPECT_NEAR(v.length_angstrom, 9.0, 1e-4);
}

TEST(Pathlines, ReEntryGivesTwoVisitsAndPersistDropsTheShortOne) {
  const Molecule mol = make_path_molecule();
  SyntheticReader r;
  const Roi roi = Roi::sphere({10, 15, 15}, 1.0);
  const PathlineResult all = extract_pathlines(mol, r, roi);
  ASSERT_TRUE(all.status.ok());
  EXPECT_EQ(visits(find(all, 4)), (Visits{{2, 3}, {6, 10}}));
  EXPECT_EQ(all.path_count, 2u);
  EXPECT_EQ(all.entries, 2u);
  EXPECT_EQ(all.exits, 2u);
  EXPECT_NEAR(all.mean_residence_ps, 0.5 * (2 + 5) / 2.0, 1e-12);
  SyntheticReader r2;
  const PathlineResult kept = extract_pathlines(mol, r2, roi, {.persist = 3});
  EXPECT_EQ(visits(find(kept, 4)), (Visits{{6, 10}}));
  EXPECT_EQ(kept.path_count, 1u);
  EXPECT_EQ(kept.molecule_count, 1u);
  SyntheticReader r3;
  const PathlineResult none = extract_pathlines(mol, r3, roi, {.persist = 6});
  EXPECT_TRUE(none.status.ok());
  EXPECT_EQ(none.molecule_count, 0u);
  EXPECT_EQ(none.path_count, 0u);
}

TEST(Pathlines, ExtensionByFramesAndByLength) {
  const Molecule mol = make_path_molecule();
  const Roi roi = Roi::sphere({10, 10, 10}, 2.6);
  for (const PathlineParams& p : {PathlineParams{.extend_frames = 2}, PathlineParams{.extend_angstrom = 1.5}}) {
    SyntheticReader r;
    const PathlineResult res = extract_pathlines(mol, r, roi, p);
    ASSERT_TRUE(res.status.ok());
    const Pathline& v = find(res, 2)->visits.at(0);
    EXPECT_EQ(v.first_frame, 8u);  // the visit itself is unchanged
    EXPECT_EQ(v.last_frame, 12u);
    EXPECT_EQ(v.path_first_frame, 6u);
    ASSERT_EQ(v.positions.size(), 9u);
    for (std::size_t k = 0; k < 9; ++k) EXPECT_NEAR(v.positions[k].x, 6.0 + double(k), 1e-6);
    EXPECT_NEAR(v.length_angstrom, 8.0, 1e-5);
  }
  // The look-back stops at the trajectory's start and at the molecule's previous visit.
  SyntheticReader r;
  const PathlineResult c = extract_pathlines(mol, r, Roi::sphere({10, 15, 15}, 1.0), {.extend_frames = 4});
  const SolventPath* m = find(c, 4);
  ASSERT_EQ(m->visits.size(), 2u);
  EXPECT_EQ(m->visits[0].path_first_frame, 0u);  // 2 frames back only
  EXPECT_EQ(m->visits[1].path_first_frame, 4u);  // not into the visit ending at frame 3
}

TEST(Pathlines, BoxAndCylinderRegions) {
  const Molecule mol = make_path_molecule();
  SyntheticReader r1, r2, r3;
  EXPECT_EQ(visits(find(extract_pathlines(mol, r1, Roi::box({7.5, 9, 9}, {12.5, 11, 11})), 2)), (Visits{{8, 12}}));
  // Across the axis: |x - 10| ≤ 2.6.  Along the axis: the end caps at 8.5 and 11.5.
  EXPECT_EQ(visits(find(extract_pathlines(mol, r2, Roi::cylinder({10, 10, 5}, {10, 10, 15}, 2.6)), 2)), (Visits{{8, 12}}));
  const PathlineResult along = extract_pathlines(mol, r3, Roi::cylinder({8.5, 10, 10}, {11.5, 10, 10}, 1.0));
  EXPECT_EQ(visits(find(along, 2)), (Visits{{9, 11}}));
  EXPECT_EQ(along.molecule_count, 1u);
}

TEST(Pathlines, PointsRegion) {
  const Molecule mol = make_path_molecule();
  SyntheticReader r;
  const PathlineResult res = extract_pathlines(mol, r, Roi::points({{10, 10, 10}, {16, 10, 10}}, 0.5));
  EXPECT_EQ(visits(find(res, 2)), (Visits{{10, 10}, {16, 16}}));
  EXPECT_EQ(res.molecule_count, 1u);
}

TEST(Pathlines, SelectionRegionCountsAnyAtomOfTheMolecule) {
  const Molecule mol = make_path_molecule();
  SyntheticReader r;
  // Only A's HW2 (offset 0, .6, .6) comes within 3 Å of resid 1, at x = 9, 10, 11.
  const PathlineResult res = extract_pathlines(mol, r, Roi::selection("within 3 of resid 1"));
  ASSERT_TRUE(res.status.ok()) << res.status.message;
  EXPECT_EQ(res.molecule_count, 1u);
  EXPECT_EQ(visits(find(res, 2)), (Visits{{9, 11}}));
  // A selection that picks no solvent now or ever is fine: zero counts.
  SyntheticReader r2;
  const PathlineResult none = extract_pathlines(mol, r2, Roi::selection("resid 1"));
  EXPECT_TRUE(none.status.ok());
  EXPECT_EQ(none.path_count, 0u);
}

TEST(Pathlines, TruncatedTrajectoryKeepsPathsUpToTheLastGoodFrame) {
  const Molecule mol = make_path_molecule();
  SyntheticReader r;
  r.broken_ = 10;
  const PathlineResult res = extract_pathlines(mol, r, Roi::sphere({10, 10, 10}, 2.6));
  EXPECT_EQ(res.status.code, StatusCode::parse_error);
  EXPECT_NE(res.status.message.find("frame 10 at byte 999"), std::string::npos) << res.status.message;
  EXPECT_NE(res.status.message.find("paths up to frame 9"), std::string::npos) << res.status.message;
  EXPECT_EQ(res.frames, 10u);
  EXPECT_EQ(visits(find(res, 2)), (Visits{{8, 9}}));
  EXPECT_EQ(res.exits, 0u);  // still inside when the file broke
}

TEST(Pathlines, BadInputIsRefusedClearly) {
  const Molecule mol = make_path_molecule();
  const Roi roi = Roi::sphere({10, 10, 10}, 2.6);
  SyntheticReader changing;
  changing.short_frame_ = 5;
  const PathlineResult c = extract_pathlines(mol, changing, roi);
  EXPECT_EQ(c.status.code, StatusCode::invalid_input);
  EXPECT_NE(c.status.message.find("frame 5 has 9 atoms, the structure 10"), std::string::npos) << c.status.message;

  SyntheticReader wrong(7);
  EXPECT_EQ(extract_pathlines(mol, wrong, roi).status.code, StatusCode::invalid_input);

  const Molecule dry = make_path_molecule(false);
  SyntheticReader one(1);
  const PathlineResult d = extract_pathlines(dry, one, roi);
  EXPECT_EQ(d.status.code, StatusCode::invalid_input);
  EXPECT_NE(d.status.message.find("matches no atoms"), std::string::npos) << d.status.message;

  SyntheticReader r;
  EXPECT_EQ(extract_pathlines(mol, r, roi, {.persist = 0}).status.code, StatusCode::invalid_input);

  // A solvent selection that picks the protein is a mistake, refused with what it picked.
  SyntheticReader p;
  PathlineParams protein;
  protein.solvent = "all";
  const PathlineResult pr = extract_pathlines(mol, p, roi, protein);
  EXPECT_EQ(pr.status.code, StatusCode::invalid_input);
  EXPECT_NE(pr.status.message.find("picks 1 protein or nucleic-acid atoms (the first in ALA 1)"), std::string::npos) << pr.status.message;
  EXPECT_EQ(pr.path_count, 0u);

  SyntheticReader far;
  const PathlineResult o = extract_pathlines(mol, far, Roi::sphere({100, 100, 100}, 2));
  EXPECT_TRUE(o.status.ok());
  EXPECT_EQ(o.path_count, 0u);
  ASSERT_EQ(o.warnings.size(), 1u);
  EXPECT_NE(o.warnings[0].find("outside the periodic cell"), std::string::npos);
}

TEST(RoiSpec, ParsesEveryKindAndSaysWhatWasExpected) {
  EXPECT_EQ(parse_roi("sphere 1 2 3 4").kind(), RoiKind::sphere);
  EXPECT_EQ(parse_roi("box 0 0 0 1 1 1").kind(), RoiKind::box);
  EXPECT_EQ(parse_roi("cylinder 0 0 0 0 0 5 2").kind(), RoiKind::cylinder);
  EXPECT_EQ(parse_roi("water and within 3 of resid 45").kind(), RoiKind::selection);
  // mol reads no files: the caller hands parse_roi its io (here tessera's own reader).
  const auto read_text = [](const std::string& path) { return io::read_file(path); };
  auto message = [&](const std::string& spec) {
    try {
      parse_roi(spec, read_text);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), spec.rfind("points", 0) == 0 && spec.find("nosuch") != std::string::npos ? StatusCode::io_error
                                                                                                     : StatusCode::invalid_input);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("sphere 1 2 3").find("expected \"sphere x y z r\""), std::string::npos);
  EXPECT_NE(message("sphere 1 2 3 -1").find("radius must be > 0"), std::string::npos);
  EXPECT_NE(message("box 1 2 3 4 5 x").find("\"x\" is not a number"), std::string::npos);
  EXPECT_NE(message("box 1 2 3 1 5 6").find("flat"), std::string::npos);
  EXPECT_NE(message("cylinder 1 1 1 1 1 1 2").find("coincide"), std::string::npos);
  EXPECT_NE(message("points /nosuch/file 2").find("cannot open points file"), std::string::npos);
  EXPECT_THROW(parse_roi("points /nosuch/file 2"), Error) << "without a reader a points spec is refused";
  EXPECT_NE(message("within of (").find("neither sphere/box/cylinder/points nor a valid selection"), std::string::npos);
  EXPECT_NE(message("").find("empty"), std::string::npos);

  const auto dir = std::filesystem::temp_directory_path() / std::string("tessera_roi_").append(std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = (dir / "pts.txt").string();
  std::ofstream(file) << "# cavity\n1 2 3\n\n4 5 6  # second\n";
  // Appended, not chained with operator+ (GCC 12's -Wrestrict false positive).
  const Roi pts = parse_roi(std::string("points ").append(file).append(" 1.5"), read_text);
  EXPECT_EQ(pts.kind(), RoiKind::points);
  EXPECT_TRUE(pts.contains({4, 5, 7}, Box{}));
  EXPECT_FALSE(pts.contains({4, 5, 8}, Box{}));
  std::ofstream(file) << "1 2\n";
  EXPECT_NE(message(std::string("points ").append(file).append(" 1")).find(":1: expected \"x y z\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(RoiSpec, MinimumImageInATriclinicCell) {
  Box cell;
  cell.present = true;
  cell.lengths = {10, 10, 10};
  cell.angles_deg = {60, 60, 90};  // a rhombic dodecahedron-like cell
  const glm::dmat3 m(cell.matrix());
  const glm::dvec3 d(0.3, -0.2, 0.1);
  const glm::dvec3 far = d + m[0] - 2.0 * m[1] + m[2];
  const glm::dvec3 back = minimum_image(far, cell);
  EXPECT_NEAR(glm::length(back - d), 0.0, 1e-5);
  EXPECT_TRUE(Roi::sphere({0, 0, 0}, 0.5).contains(far, cell));
}

}  // namespace
}  // namespace tessera::mol
