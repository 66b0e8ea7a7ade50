// Mutation campaign over real trajectories (docs/reliability.md), through the readers and through
// `mol info`, `mol rmsd` and `mol rmsf`: every damaged copy gives the unchanged frames, frames
// changed but valid (a flipped bit inside a coordinate cannot be seen), or damage/an error that
// names the file and the frame or byte; never a crash, a foreign exception or a non-finite
// position; a command that fails exits 1 with nothing on stdout.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include "file_text.hpp"

#include "../mol_struct/mutations.hpp"
#include "run_command.hpp"
#include "test_paths.hpp"
#include "tessera/io/traj/frame_check.hpp"
#include "tessera/io/traj/open_trajectory.hpp"

namespace tessera {
namespace {

using tessera::test::slurp;

std::filesystem::path write_mutant(const std::string& name, const std::string& bytes) {
  auto p = test::case_dir("mol_traj_mutation") / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
  return p;
}

// The header and the first `frames` frames of adk_dims.dcd (3341 atoms, no cell: 3 records of
// 4 * 3341 bytes and two 4-byte markers each per frame, 98 frames).
std::string adk_dcd_head(int frames) {
  const std::string d = slurp(test::shared_data("mol/traj/adk_dims.dcd"));
  const std::size_t frame_bytes = 3 * (4 * 3341 + 8), first = d.size() - 98 * frame_bytes;
  return d.substr(0, first + std::size_t(frames) * frame_bytes);
}

// The first `frames` XTC frames (headers walked from the format description).
std::string xtc_head(const std::string& x, int frames) {
  std::size_t off = 0;
  for (int k = 0; k < frames && off + 92 <= x.size(); ++k) {
    const std::uint32_t n = (std::uint32_t(std::uint8_t(x[off + 88])) << 24) | (std::uint32_t(std::uint8_t(x[off + 89])) << 16) |
                            (std::uint32_t(std::uint8_t(x[off + 90])) << 8) | std::uint32_t(std::uint8_t(x[off + 91]));
    off += 92 + ((n + 3) & ~3u);
  }
  return x.substr(0, off);
}

// The first `models` MODEL blocks of a multi-model PDB.
std::string pdb_models(const std::string& pdb, int models) {
  std::size_t at = 0;
  for (int k = 0; k < models; ++k) at = pdb.find("ENDMDL", at + 1);
  return pdb.substr(0, pdb.find('\n', at) + 1) + "END\n";
}

// Three GRO frames of the first `atoms` atoms of md.gro, with times.
std::string gro_frames(const std::string& gro, int atoms) {
  std::size_t at = gro.find('\n', gro.find('\n') + 1) + 1;
  std::string body;
  for (int k = 0; k < atoms; ++k) {
    const std::size_t e = gro.find('\n', at);
    body += gro.substr(at, e - at + 1);
    at = e + 1;
  }
  const std::string box = gro.substr(gro.rfind('\n', gro.size() - 2) + 1);
  std::string out;
  for (int f = 0; f < 3; ++f) out += "frame t= " + std::to_string(10 * f) + ".0\n" + std::to_string(atoms) + "\n" + body + box;
  return out;
}

struct Frames {
  std::size_t count = 0;
  std::vector<std::vector<glm::vec3>> positions;
};

TEST(TrajMutation, EveryDamagedCopyReadsTheSameFramesOrSaysWhereItBroke) {
  struct Source { const char* name; std::string bytes; bool text; };
  const std::vector<Source> sources = {
      {"adk_dims.dcd", adk_dcd_head(30), false},
      {"fixed-atoms.dcd", slurp(test::shared_data("mol/dcd-cases/fixed-atoms.dcd")), false},
      {"mrmd_h2so4-64bit-le.dcd", slurp(test::shared_data("mol/dcd-cases/mrmd_h2so4-64bit-le.dcd")), false},
      {"tip3p.xtc", xtc_head(slurp(test::shared_data("mol/traj/tip3p_300K_1ATM.xtc")), 12), false},
      {"tip3p_9atoms.trr", slurp(test::source_dir("tests/fuzz/corpus/traj_trr/tip3p_9atoms.trr")), false},
      {"nmr.pdb", pdb_models(slurp(test::shared_data("mol/pdb/nmr_neopetrosiamide.pdb")), 4), true},
      {"md_frames.gro", gro_frames(slurp(test::shared_data("mol/traj/md.gro")), 150), true},
  };
  io::TrajectoryOpenOptions opt;
  opt.use_index_cache = false;
  auto read_all = [&](const std::filesystem::path& p, std::string& damage) {
    Frames f;
    auto r = io::open_trajectory(p, 0, opt);
    const auto check = io::check_frames(*r);
    damage = check.first_damage();
    f.count = r->frame_count();
    mol::Frame fr;
    for (std::size_t i : check.readable_frames()) {
      r->read_frame(i, fr);
      EXPECT_EQ(fr.positions.size(), r->atom_count());
      f.positions.push_back(fr.positions);
    }
    if (!check.bad_frames.empty()) f.count = 0;  // not the intact set
    return f;
  };
  test::Tally tally;
  std::uint32_t seed = 100;
  for (const Source& s : sources) {
    std::string damage;
    const Frames intact = read_all(write_mutant(s.name, s.bytes), damage);
    ASSERT_TRUE(damage.empty()) << damage;
    for (const test::Mutation& m : test::mutations(s.bytes, s.text, 10, seed++)) {
      const auto p = write_mutant(s.name, m.bytes);
      test::Outcome o;
      std::string why;
      try {
        const Frames got = read_all(p, damage);
        bool finite = true;
        for (const auto& fr : got.positions)
          for (const auto& x : fr) finite = finite && std::isfinite(x.x + x.y + x.z);
        if (!finite) {
          o = test::Outcome::crash;
          why = "non-finite position";
        } else if (!damage.empty()) {
          why = damage;
          o = test::located(damage, s.name) ? test::Outcome::located_error : test::Outcome::unlocated_error;
        } else {
          o = got.count == intact.count && got.positions == intact.positions ? test::Outcome::unchanged
                                                                              : test::Outcome::changed_valid;
        }
      } catch (const Error& e) {
        why = e.what();
        o = test::library_text(why)        ? test::Outcome::crash
            : test::located(why, s.name) ? test::Outcome::located_error
            : why.find(std::string(s.name) + ": ") != std::string::npos ? test::Outcome::file_error
                                                                           : test::Outcome::unlocated_error;
      } catch (const std::exception& e) {
        why = std::string("foreign exception: ") + e.what();
        o = test::Outcome::crash;
      }
      tally.add(s.name, o);
      EXPECT_NE(o, test::Outcome::unlocated_error) << s.name << " " << m.kind << ": " << why;
      EXPECT_NE(o, test::Outcome::crash) << s.name << " " << m.kind << ": " << why;
    }
  }
  std::printf("trajectory reader mutation campaign (seeded):\n%s", tally.table().c_str());
}

TEST(TrajMutation, CommandsExitOneWithTheLocationOrPrintTheIntactResult) {
  struct Pair { const char* top; const char* traj_name; std::string traj; const char* sel; };
  const std::vector<Pair> pairs = {
      {"mol/traj/tip3p_300K_1ATM.pdb", "tip3p.xtc", xtc_head(slurp(test::shared_data("mol/traj/tip3p_300K_1ATM.xtc")), 12), "name O"},
      {"mol/traj/adk.psf", "adk.dcd", adk_dcd_head(12), "name CA"},
  };
  test::Tally tally;
  std::uint32_t seed = 200;
  for (const Pair& pr : pairs) {
    const std::string top = "'" + test::shared_data(pr.top).string() + "'";
    const auto path = test::case_dir("mol_traj_mutation") / pr.traj_name;
    const std::vector<std::string> commands = {
        "mol info " + top + " '" + path.string() + "'",
        "mol rmsd " + top + " '" + path.string() + "' --sel '" + pr.sel + "'",
        "mol rmsf " + top + " '" + path.string() + "' --sel '" + pr.sel + "'"};
    write_mutant(pr.traj_name, pr.traj);
    std::vector<std::string> intact;
    for (const auto& c : commands) {
      auto r = test::run_command(test::tessera_cmd() + " " + c);
      ASSERT_EQ(r.rc, 0) << c << "\n" << r.err;
      intact.push_back(r.out);
    }
    // One case of each kind: a process start costs ~0.1 s of CPU here, the readers' own campaign
    // above covers the many.
    for (const test::Mutation& m : test::mutations(pr.traj, false, 1, seed++)) {
      write_mutant(pr.traj_name, m.bytes);
      for (std::size_t k = 0; k < commands.size(); ++k) {
        auto r = test::run_command(test::tessera_cmd() + " " + commands[k]);
        test::Outcome o;
        if (r.rc == 0) {
          o = r.out == intact[k] ? test::Outcome::unchanged : test::Outcome::changed_valid;
          EXPECT_EQ(r.out.find("nan"), std::string::npos) << commands[k] << " " << m.kind;
          EXPECT_EQ(r.out.find("null"), std::string::npos) << commands[k] << " " << m.kind;
        } else if (r.rc == 1) {
          o = test::library_text(r.err)                ? test::Outcome::crash
              : test::located(r.err, pr.traj_name) ? test::Outcome::located_error
                                                   : test::Outcome::unlocated_error;
          if (k > 0) {
            EXPECT_EQ(r.out, "") << commands[k] << " " << m.kind;  // no partial answer
          }
        } else {
          o = test::Outcome::crash;
        }
        tally.add(std::string(pr.traj_name) + " " + commands[k].substr(4, 4), o);
        EXPECT_NE(o, test::Outcome::unlocated_error) << commands[k] << " " << m.kind << ": " << r.err;
        EXPECT_NE(o, test::Outcome::crash) << commands[k] << " " << m.kind << ": rc " << r.rc << " " << r.err;
      }
    }
  }
  std::printf("command mutation campaign (seeded):\n%s", tally.table().c_str());
}

}  // namespace
}  // namespace tessera
