// Frame index cache, FrameSource (LRU + prefetch thread), random access and O(atoms) memory.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "test_paths.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/analysis/align.hpp"
#include "tessera/mol/traj/frame_cache.hpp"

namespace tessera {
namespace {

TEST(TrajIndex, CachedIndexIsWrittenReusedAndKeyedByFile) {
  auto dir = test::out_dir("mol_traj_index_cache");
  std::filesystem::remove_all(dir);
  io::TrajectoryOpenOptions o;
  o.cache_dir = dir;
  auto src = test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc");
  auto a = io::open_trajectory(src, 0, o);
  std::size_t files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) files += e.path().string().ends_with(".tessera-index");
  EXPECT_EQ(files, 1u);
  auto b = io::open_trajectory(src, 0, o);  // from the cache
  ASSERT_EQ(a->frame_count(), b->frame_count());
  mol::Frame fa, fb;
  a->read_frame(123, fa);
  b->read_frame(123, fb);
  EXPECT_EQ(fa.positions, fb.positions);
  // A copy with another mtime/size gets its own index, and a stale cache entry is not trusted.
  auto copy = dir / "copy.xtc";
  std::filesystem::copy_file(test::shared_data("mol/traj/md.xtc"), copy);
  auto c = io::open_trajectory(copy, 0, o);
  EXPECT_EQ(c->frame_count(), 51u);
  std::filesystem::resize_file(copy, std::filesystem::file_size(copy) / 2);
  auto d = io::open_trajectory(copy, 0, o);
  EXPECT_LT(d->frame_count(), 51u);
  EXPECT_TRUE(d->damage().damaged);
}

TEST(FrameSource, ServesSameFramesAsReaderAndPrefetchesInPlayDirection) {
  io::TrajectoryOpenOptions o;
  o.use_index_cache = false;
  auto src = test::shared_data("mol/traj/md.xtc");
  auto direct = io::open_trajectory(src, 0, o);
  mol::FrameSource source(io::open_trajectory(src, 0, o), {.cache_frames = 6, .prefetch = 3});
  ASSERT_EQ(source.frame_count(), 51u);
  mol::Frame f;
  for (std::size_t i = 0; i < 20; ++i) {
    auto shared = source.request(i, +1);
    direct->read_frame(i, f);
    ASSERT_EQ(shared->index, i);
    ASSERT_EQ(shared->positions, f.positions);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  // Wait for the worker to decode ahead, then the next frame must be a hit.
  for (int k = 0; k < 200 && !source.try_get(20); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  auto before = source.stats();
  auto next = source.request(20, +1);
  EXPECT_EQ(source.stats().hits, before.hits + 1);
  EXPECT_GT(before.prefetched, 0u);
  // Backwards playback prefetches frames below.
  source.request(40, -1);
  for (int k = 0; k < 200 && !source.try_get(39); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_TRUE(source.try_get(39) != nullptr);
  // Frames handed out stay valid after eviction (shared ownership, no copies needed by readers).
  auto keep = source.request(0);
  for (std::size_t i = 10; i < 30; ++i) source.request(i);
  direct->read_frame(0, f);
  EXPECT_EQ(keep->positions, f.positions);
}

// The worker is held inside its first decode (a transform that waits on the worker thread only),
// so the queue's content at each request is known exactly and nothing races the counts.
TEST(FrameSource, ScrubbingDropsQueuedPrefetchUndecoded) {
  io::TrajectoryOpenOptions o;
  o.use_index_cache = false;
  mol::FrameSource source(io::open_trajectory(test::shared_data("mol/traj/adk_dims.dcd"), 0, o), {.cache_frames = 8, .prefetch = 3});
  struct Gate {
    std::mutex m;
    std::condition_variable cv;
    bool open = false;
    std::vector<std::size_t> worker_frames;  // frames the worker decoded, in order
  };
  auto gate = std::make_shared<Gate>();
  const auto test_thread = std::this_thread::get_id();
  source.set_transform([gate, test_thread](mol::Frame& fr) {
    if (std::this_thread::get_id() == test_thread) return;
    std::unique_lock lock(gate->m);
    gate->worker_frames.push_back(fr.index);
    gate->cv.notify_all();
    gate->cv.wait(lock, [&] { return gate->open; });
  });
  source.request(5);  // queue 6 7 8; the worker takes 6 and blocks in it
  {
    std::unique_lock lock(gate->m);
    ASSERT_TRUE(gate->cv.wait_for(lock, std::chrono::seconds(30), [&] { return !gate->worker_frames.empty(); }));
    ASSERT_EQ(gate->worker_frames, std::vector<std::size_t>{6});
  }
  EXPECT_EQ(source.stats().cancelled, 0u);
  source.request(60);  // drops 7 8, queues 61 62 63
  EXPECT_EQ(source.stats().cancelled, 2u);
  source.request(17);  // drops 61 62 63, queues 18 19 20
  EXPECT_EQ(source.stats().cancelled, 5u);
  EXPECT_EQ(source.stats().prefetched, 0u);
  {
    std::lock_guard lock(gate->m);
    gate->open = true;
  }
  gate->cv.notify_all();
  for (int k = 0; k < 3000 && source.stats().prefetched < 4; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(source.stats().prefetched, 4u);
  std::lock_guard lock(gate->m);
  // Only the frame in flight and the last position's queue were decoded: 7 8 61 62 63 never were.
  EXPECT_EQ(gate->worker_frames, (std::vector<std::size_t>{6, 18, 19, 20}));
}

TEST(FrameSource, TransformAppliesToServedFrames) {
  io::TrajectoryOpenOptions o;
  o.use_index_cache = false;
  auto src = test::shared_data("mol/traj/adk_dims.dcd");
  auto direct = io::open_trajectory(src, 0, o);
  mol::FrameSource source(io::open_trajectory(src, 0, o), {.cache_frames = 4, .prefetch = 3});
  source.request(49);  // cached and queued frames from before the transform must not be served
  mol::Frame ref;
  direct->read_frame(0, ref);
  mol::FrameAligner aligner(ref.positions, {});
  source.set_transform([aligner](mol::Frame& fr) { aligner(fr); });  // by value: the worker may run it until source dies
  for (std::size_t i : {50u, 49u}) {
    auto aligned = source.request(i);
    mol::Frame raw;
    direct->read_frame(i, raw);
    double fitted = mol::rmsd_no_fit(aligned->positions, ref.positions, {});
    EXPECT_NEAR(fitted, mol::kabsch_fit(raw.positions, ref.positions, {}).rmsd, 1e-4) << "frame " << i;
    EXPECT_LT(fitted, mol::rmsd_no_fit(raw.positions, ref.positions, {}));
  }
  EXPECT_TRUE(source.worker_status().ok());
}

// Random access on a fresh source (cache miss, decode on the calling thread) serves the frame asked
// for; its latency is a benchmark (bench_traj_read random_access, docs/performance.md), not a test.
TEST(FrameSource, AnyFrameInAnyOrderIsTheFrameAskedFor) {
  io::TrajectoryOpenOptions o;
  o.cache_dir = test::out_dir("mol_traj_index");
  const auto src = test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc");
  auto seq = io::open_trajectory(src, 0, o);
  mol::FrameSource source(io::open_trajectory(src, 0, o), {.cache_frames = 2, .prefetch = 0});
  mol::Frame f;
  for (std::size_t i : {199u, 3u, 150u, 77u, 0u, 120u, 42u}) {
    auto got = source.request(i);
    seq->read_frame(i, f);
    ASSERT_EQ(got->index, i);
    EXPECT_EQ(got->positions, f.positions) << "frame " << i;
    EXPECT_EQ(got->time_ps, f.time_ps) << "frame " << i;
  }
  EXPECT_EQ(source.stats().misses, 7u);
}

long rss_kb() {
  std::ifstream is("/proc/self/status");
  std::string line;
  while (std::getline(is, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

TEST(FrameSource, PlayingKeepsMemoryIndependentOfFrameCount) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan's quarantine keeps freed frames resident, so RSS says nothing here";
#endif
  io::TrajectoryOpenOptions o;
  o.cache_dir = test::out_dir("mol_traj_index");
  mol::FrameSource source(io::open_trajectory(test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc"), 0, o));
  const double frame_kb = double(source.atom_count()) * sizeof(glm::vec3) / 1024.0;
  for (std::size_t i = 0; i < 20; ++i) source.request(i);
  const long after_20 = rss_kb();
  for (std::size_t i = 20; i < source.frame_count(); ++i) source.request(i);
  const long after_all = rss_kb();
  ASSERT_GT(after_20, 0);
  // 180 more frames would be ~62 MB if kept; the cache holds 8 frames (~2.8 MB) at most.
  EXPECT_LT(double(after_all - after_20), 12 * frame_kb) << "RSS grew from " << after_20 << " kB to " << after_all << " kB";
}

}  // namespace
}  // namespace tessera

namespace tessera {
namespace {

TEST(TrajRandomAccess, FixedAtomDcdAndXtcGiveSameFramesInAnyOrder) {
  io::TrajectoryOpenOptions o;
  o.use_index_cache = false;
  for (const char* rel : {"mol/dcd-cases/fixed-atoms.dcd", "mol/traj/cobrotoxin.xtc", "mol/dcd-cases/water.pdb"}) {
    SCOPED_TRACE(rel);
    auto seq = io::open_trajectory(test::shared_data(rel), 0, o);
    std::vector<mol::Frame> frames(seq->frame_count());
    for (std::size_t i = 0; i < frames.size(); ++i) seq->read_frame(i, frames[i]);
    auto rnd = io::open_trajectory(test::shared_data(rel), 0, o);
    mol::Frame f;
    for (std::size_t i = frames.size(); i-- > 0;) {
      rnd->read_frame(i, f);
      ASSERT_EQ(f.positions, frames[i].positions) << "frame " << i;
      EXPECT_EQ(f.time_ps, frames[i].time_ps);
    }
  }
}

TEST(TrajMakeWhole, WatersOfTem1AreWholeAfterMakeWhole) {
  // Residue groups from the GRO structure: every O-H distance in water must be < 1.2 Å.
  io::TrajectoryOpenOptions o;
  o.use_index_cache = false;
  auto r = io::open_trajectory(test::shared_data("mol/traj/tem1/tem1_water_40ps.gro"), 0, o);
  mol::Frame f;
  r->read_frame(0, f);
  // tem1: protein first, then 8,512 three-site waters, then 7 ions at the end.
  const std::uint32_t n = std::uint32_t(f.positions.size()), water0 = n - 7 - 3 * 8512;
  std::vector<std::uint32_t> groups;
  for (std::uint32_t a = water0; a < n - 7; a += 3) groups.push_back(a);
  groups.push_back(n - 7);
  auto longest = [&] {
    float worst = 0;
    for (std::size_t g = 0; g + 1 < groups.size(); ++g)
      for (std::uint32_t a = groups[g] + 1; a < groups[g + 1]; ++a)
        worst = std::max(worst, glm::distance(f.positions[a], f.positions[groups[g]]));
    return worst;
  };
  // Wrap some hydrogens across the cell to make the test independent of the file's state.
  const glm::mat3 m = f.box.matrix();
  for (std::size_t g = 0; g + 1 < groups.size(); g += 7) f.positions[groups[g] + 1] += m[g % 3];
  EXPECT_GT(longest(), 30.0f);
  mol::make_whole(f, groups);
  EXPECT_LT(longest(), 1.2f);
}

}  // namespace
}  // namespace tessera

#include "tessera/mol/analysis/rmsd.hpp"
#include "tessera/mol/analysis/rmsf.hpp"

namespace tessera {
namespace {

// Progress that cancels itself once the work passes a fraction.
TEST(TrajAnalysis, RmsfAndRmsdReportProgressAndStopWhenCancelled) {
  io::TrajectoryOpenOptions o;
  o.use_index_cache = false;
  auto r = io::open_trajectory(test::shared_data("mol/traj/adk_dims.dcd"), 0, o);
  Progress progress;
  mol::RmsfParams p;
  auto done = mol::rmsf(*r, p, progress);
  EXPECT_TRUE(done.status.ok());
  EXPECT_DOUBLE_EQ(progress.fraction(), 1.0);
  EXPECT_EQ(done.rmsf_angstrom.size(), r->atom_count());
  Progress cancelled;
  cancelled.cancel();
  auto c = mol::rmsf(*r, p, cancelled);
  EXPECT_EQ(c.status.code, StatusCode::cancelled);
  EXPECT_TRUE(c.rmsf_angstrom.empty());
  auto d = mol::rmsd_over_time(*r, {}, cancelled);
  EXPECT_EQ(d.status.code, StatusCode::cancelled);
  mol::RmsdParams bad;
  bad.reference_frame = 1000;
  EXPECT_EQ(mol::rmsd_over_time(*r, bad, Progress::none()).status.code, StatusCode::invalid_input);
}

}  // namespace
}  // namespace tessera
