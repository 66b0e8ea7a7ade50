#pragma once
// Runs long work off the UI thread. Each job gets a Progress token; its completion callback runs on
// the thread that calls poll() (the UI thread), so results are applied without locking the model.
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"

namespace tessera {

struct JobInfo {
  int id = 0;
  std::string name;
  double fraction = 0;  // 0..1
  std::string stage;
  bool running = false;  // false: queued
};

class JobRunner {
 public:
  using Work = std::function<void(Progress&)>;     // may throw; Cancelled maps to Status::cancelled
  using Done = std::function<void(const Status&)>; // runs inside poll()

  explicit JobRunner(int threads = 1);
  ~JobRunner();  // cancels everything and joins
  JobRunner(const JobRunner&) = delete;
  JobRunner& operator=(const JobRunner&) = delete;

  int submit(std::string name, Work work, Done done = {});
  void cancel(int id);
  void cancel_all();
  /// Runs the completion callbacks of finished jobs; returns how many ran.
  int poll();
  /// Blocks until every submitted job finished, then polls (CLI and tests).
  void wait_all();
  std::vector<JobInfo> jobs() const;
  bool busy() const;

 private:
  struct Job;
  void worker_loop();

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<std::shared_ptr<Job>> queue_;
  std::vector<std::shared_ptr<Job>> running_;
  std::vector<std::pair<Done, Status>> finished_;
  std::vector<std::thread> threads_;
  int next_id_ = 1;
  bool stop_ = false;
};

}  // namespace tessera
