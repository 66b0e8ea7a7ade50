// The rank protocol of mpirun tessera mol pathlines (run_on_ranks, docs/pathlines_mpi.md) seen
// from one rank at a time with a scripted group: whatever fails where, every rank makes the same
// collective calls in the same order (so none waits forever), rank 0 alone reports, and every
// rank ends non-zero when any failed.
#include <gtest/gtest.h>

#include "tessera/app/process_group.hpp"

namespace tessera::cli {
namespace {

// One rank of three; the other ranks' part is scripted: whether one of them fails before the
// agreement, and whether rank 0 failed after it (what all_ok tells the others).
class ScriptedGroup final : public ProcessGroup {
 public:
  ScriptedGroup(int rank, bool other_fails, bool rank0_fails_late = false)
      : rank_(rank), other_fails_(other_fails), rank0_fails_late_(rank0_fails_late) {}
  int rank() const override { return rank_; }
  int size() const override { return 3; }
  int local_size() const override { return 3; }
  Status agree(const Status& mine) override {
    calls.push_back("agree");
    agreed_ = true;
    if (mine.ok() && !other_fails_) return Status::success();
    failed_ = true;
    if (rank_ != 0) return Status::error(StatusCode::internal, "");
    return !mine.ok() ? Status::error(mine.code, mine.message + " (rank 0 of 3)")
                      : Status::error(StatusCode::parse_error, "md.xtc: frame 170: bad data (rank 2 of 3)");
  }
  std::vector<std::string> gather(const std::string& mine) override {
    calls.push_back("gather");
    return rank_ == 0 ? std::vector<std::string>{mine, "b1", "b2"} : std::vector<std::string>{};
  }
  bool all_ok(bool mine) override {
    calls.push_back(mine ? "all_ok(true)" : "all_ok(false)");
    return mine && !(rank_ != 0 && rank0_fails_late_);
  }
  std::vector<std::string> calls;

 private:
  int rank_;
  bool other_fails_, rank0_fails_late_;
};

using Calls = std::vector<std::string>;

// What pathlines_on_ranks does: agree on the local status, then gather.
void tracked(ProcessGroup& g, const Status& local) {
  const Status all = g.agree(local);
  if (!all.ok()) {
    if (g.rank() == 0) throw Error(all.code, all.message);
    throw FailedElsewhere{};
  }
  g.gather("block");
}

TEST(RankAgreement, AllWellEveryRankAgreesGathersAndConfirms) {
  for (int rank : {0, 1}) {
    ScriptedGroup g(rank, false);
    int exit_code = 0;
    run_on_ranks(&g, exit_code, [&] { tracked(g, Status::success()); });
    EXPECT_EQ(exit_code, 0);
    EXPECT_EQ(g.calls, (Calls{"agree", "gather", "all_ok(true)"})) << rank;
  }
}

TEST(RankAgreement, ARankFailingBeforeTheAgreementJoinsItAndRankZeroSaysWhy) {
  // Rank 1 cannot even read the topology: it never reaches tracked(), run_on_ranks agrees for it.
  ScriptedGroup one(1, false);
  int exit_code = 0;
  run_on_ranks(&one, exit_code, [] { throw Error(StatusCode::io_error, "top.pqr: no such file"); });
  EXPECT_EQ(exit_code, 1);
  EXPECT_EQ(one.calls, (Calls{"agree"}));
  // Rank 0, whose own work went well, hears of it at its agreement and reports it once.
  ScriptedGroup zero(0, true);
  exit_code = 0;
  try {
    run_on_ranks(&zero, exit_code, [&] { tracked(zero, Status::success()); });
    ADD_FAILURE() << "rank 0 must report the other rank's failure";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), StatusCode::parse_error);
    EXPECT_NE(std::string(e.what()).find("(rank 2 of 3)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(zero.calls, (Calls{"agree"}));
  // A good rank other than 0 exits 1 without a word.
  ScriptedGroup two(2, true);
  exit_code = 0;
  run_on_ranks(&two, exit_code, [&] { tracked(two, Status::success()); });
  EXPECT_EQ(exit_code, 1);
  EXPECT_EQ(two.calls, (Calls{"agree"}));
}

TEST(RankAgreement, RankZeroFailingAfterTheGatherMakesEveryRankFail) {
  ScriptedGroup zero(0, false);
  int exit_code = 0;
  EXPECT_THROW(run_on_ranks(&zero, exit_code, [&] {
                 tracked(zero, Status::success());
                 throw Error(StatusCode::io_error, "out.csv: disk full");
               }),
               Error);
  EXPECT_EQ(zero.calls, (Calls{"agree", "gather", "all_ok(false)"}));
  ScriptedGroup one(1, false, true);
  exit_code = 0;
  run_on_ranks(&one, exit_code, [&] { tracked(one, Status::success()); });
  EXPECT_EQ(exit_code, 1);
  EXPECT_EQ(one.calls, (Calls{"agree", "gather", "all_ok(true)"}));
}

TEST(RankAgreement, WithoutAGroupTheBodyJustRuns) {
  int exit_code = 0, runs = 0;
  run_on_ranks(nullptr, exit_code, [&] { ++runs; });
  EXPECT_EQ(runs, 1);
  EXPECT_THROW(run_on_ranks(nullptr, exit_code, [] { throw Error(StatusCode::invalid_input, "x"); }), Error);
}

}  // namespace
}  // namespace tessera::cli
