#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "tessera/core/job_runner.hpp"

using namespace tessera;

TEST(JobRunner, RunsWorkOffThreadAndCompletesOnPoll) {
  JobRunner jobs(2);
  std::atomic<std::thread::id> worker_id;
  Status got = Status::error(StatusCode::internal, "not run");
  jobs.submit("work", [&](Progress& p) { worker_id = std::this_thread::get_id(); p.report(1.0); },
              [&](const Status& s) { got = s; });
  jobs.wait_all();
  EXPECT_TRUE(got.ok());
  EXPECT_NE(worker_id.load(), std::this_thread::get_id());
}

TEST(JobRunner, CancelStopsACooperativeJob) {
  JobRunner jobs(1);
  std::atomic<bool> started{false};
  Status got;
  int id = jobs.submit("spin", [&](Progress& p) {
    started = true;
    for (;;) { p.check(); std::this_thread::sleep_for(std::chrono::milliseconds(1)); }
  }, [&](const Status& s) { got = s; });
  while (!started) std::this_thread::yield();
  jobs.cancel(id);
  jobs.wait_all();
  EXPECT_EQ(got.code, StatusCode::cancelled);
  EXPECT_FALSE(jobs.busy());
}

TEST(JobRunner, ErrorsBecomeStatusNotCrash) {
  JobRunner jobs(1);
  Status got;
  jobs.submit("fail", [](Progress&) { throw Error(StatusCode::io_error, "disk gone"); },
              [&](const Status& s) { got = s; });
  jobs.wait_all();
  EXPECT_EQ(got.code, StatusCode::io_error);
  EXPECT_EQ(got.message, "disk gone");
}
