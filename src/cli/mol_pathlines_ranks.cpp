#include "mol_pathlines_ranks.hpp"

#include <algorithm>
#include <memory>
#include <thread>
#include <vector>

#include "mol_frames.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/solvent/pathline_block_codec.hpp"
#include "tessera/mol/solvent/pathline_blocks.hpp"
#include "tessera/mol/traj/read_ahead.hpp"

namespace tessera::cli {
namespace {

constexpr const char* kSkipHintRanks = " (--skip-bad-frames analyses the readable frames, in one process without mpirun)";
constexpr const char* kSkipRefused = "; --skip-bad-frames runs in one process only (without mpirun)";

// This rank's block, tracked on readers of its own (I/O per rank: nothing but results travels).
std::string track_my_block(const ProcessGroup& group, const mol::Molecule& mol, const std::string& trajectory,
                           const mol::Roi& roi, const mol::PathlineParams& params, int threads, bool skip_bad_frames) {
  std::unique_ptr<mol::TrajectoryReader> reader = io::open_trajectory(trajectory, mol.atom_count());
  const mol::TrajectoryDamage& damage = reader->damage();
  if (damage.damaged)
    throw Error(StatusCode::parse_error,
                std::string(damage.message).append(skip_bad_frames ? kSkipRefused : kSkipHintRanks));
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned n_threads = threads > 0 ? unsigned(threads) : std::max(1u, cores / unsigned(std::max(1, group.local_size())));
  const std::vector<mol::FrameBlock> blocks = mol::split_frames(reader->frame_count(), std::size_t(group.size()));
  const mol::FrameBlock mine = blocks[std::size_t(group.rank())];
  if (n_threads > 1 && !mine.empty()) {
    std::vector<std::unique_ptr<mol::TrajectoryReader>> readers;
    readers.push_back(std::move(reader));
    for (unsigned k = 1; k < n_threads; ++k) readers.push_back(io::open_trajectory(trajectory, mol.atom_count()));
    reader = std::make_unique<mol::ReadAheadReader>(std::move(readers), 4 * n_threads);
  }
  const mol::PathlineBlock block = mol::track_pathline_block(mol, *reader, roi, params, mine);
  if (!block.status.ok()) {
    std::string message = block.status.message;
    if (block.status.code == StatusCode::parse_error)
      message.append(skip_bad_frames ? kSkipRefused : kSkipHintRanks);
    throw Error(block.status.code, message);
  }
  return mol::encode_block(block);
}

}  // namespace

mol::PathlineResult pathlines_on_ranks(ProcessGroup& group, const mol::Molecule& mol, const std::string& trajectory,
                                       const mol::Roi& roi, const mol::PathlineParams& params, int threads,
                                       bool skip_bad_frames) {
  std::string bytes;
  const Status mine = capture_status([&] { bytes = track_my_block(group, mol, trajectory, roi, params, threads, skip_bad_frames); });
  // Agree before gathering: a rank that failed sends no block, and nobody waits for one.
  const Status all = group.agree(mine);
  if (!all.ok()) {
    if (group.rank() == 0) throw Error(all.code, all.message);
    throw FailedElsewhere{};
  }
  std::vector<std::string> parts = group.gather(bytes);
  bytes = {};
  if (group.rank() != 0) return {};
  std::vector<mol::PathlineBlock> blocks;
  for (std::string& p : parts) {
    blocks.push_back(mol::decode_block(p));
    p = {};
  }
  mol::PathlineResult r = mol::stitch_blocks(mol, params, std::move(blocks));
  if (!r.status.ok()) throw Error(r.status.code, r.status.message);
  return r;
}

}  // namespace tessera::cli
