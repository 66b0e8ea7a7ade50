// ReadAheadReader: the same frames as one reader, in order or not, errors where they happen
// (synthetic readers; read_ahead_xtc_test.cpp has the real XTC). Also built under
// ThreadSanitizer (scripts/tsan.sh).
#include <gtest/gtest.h>

#include <memory>

#include "tessera/mol/traj/read_ahead.hpp"

namespace tessera::mol {
namespace {

class Counting final : public TrajectoryReader {
 public:
  explicit Counting(std::size_t broken = ~std::size_t(0)) : broken_(broken) {}
  std::size_t frame_count() const override { return 50; }
  std::size_t atom_count() const override { return 3; }
  const char* format() const override { return "test"; }
  void read_frame(std::size_t i, Frame& out) override {
    if (i == broken_) throw Error(StatusCode::parse_error, "frame " + std::to_string(i) + ": broken");
    out.index = i;
    out.time_ps = 0.5 * double(i);
    out.positions.assign(3, glm::vec3(float(i), float(2 * i), float(i % 7)));
  }

 private:
  std::size_t broken_;
};

std::unique_ptr<ReadAheadReader> make(std::size_t n, std::size_t window, std::size_t broken = ~std::size_t(0)) {
  std::vector<std::unique_ptr<TrajectoryReader>> rs;
  for (std::size_t k = 0; k < n; ++k) rs.push_back(std::make_unique<Counting>(broken));
  return std::make_unique<ReadAheadReader>(std::move(rs), window);
}

TEST(ReadAhead, DeliversEveryFrameInOrderWithAnyNumberOfReaders) {
  for (std::size_t n : {1u, 2u, 3u})
    for (std::size_t window : {1u, 4u, 16u}) {
      auto r = make(n, window);
      Frame f;
      for (std::size_t i = 0; i < r->frame_count(); ++i) {
        r->read_frame(i, f);
        ASSERT_EQ(f.index, i) << n << " readers, window " << window;
        ASSERT_EQ(f.positions.at(2), glm::vec3(float(i), float(2 * i), float(i % 7)));
      }
    }
}

TEST(ReadAhead, AReadOutOfOrderRestartsThere) {
  auto r = make(2, 4);
  Frame f;
  for (std::size_t i : {0u, 1u, 2u, 30u, 31u, 5u, 6u, 49u, 0u}) {
    r->read_frame(i, f);
    EXPECT_EQ(f.index, i);
  }
  EXPECT_THROW(r->read_frame(50, f), Error);
}

TEST(ReadAhead, AnErrorIsThrownForItsFrameAndTheNextFramesStillCome) {
  auto r = make(3, 6, 7);
  Frame f;
  for (std::size_t i = 0; i < 7; ++i) r->read_frame(i, f);
  try {
    r->read_frame(7, f);
    FAIL() << "frame 7 is broken";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), StatusCode::parse_error);
    EXPECT_NE(std::string(e.what()).find("frame 7"), std::string::npos);
  }
  r->read_frame(8, f);
  EXPECT_EQ(f.index, 8u);
}

TEST(ReadAhead, StoppingMidStreamJoinsTheWorkers) {
  for (int k = 0; k < 20; ++k) {
    auto r = make(2, 8);
    Frame f;
    r->read_frame(0, f);
  }  // destructors must not hang with decodes in flight
}

}  // namespace
}  // namespace tessera::mol
