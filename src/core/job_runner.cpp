#include "tessera/core/job_runner.hpp"

#include <algorithm>
#include <exception>

namespace tessera {

struct JobRunner::Job {
  int id;
  std::string name;
  Work work;
  Done done;
  Progress progress;
};

JobRunner::JobRunner(int threads) {
  for (int i = 0; i < std::max(1, threads); ++i) threads_.emplace_back([this] { worker_loop(); });
}

JobRunner::~JobRunner() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    for (auto& j : running_) j->progress.cancel();
    queue_.clear();
  }
  wake_.notify_all();
  for (auto& t : threads_) t.join();
}

int JobRunner::submit(std::string name, Work work, Done done) {
  auto job = std::make_shared<Job>();
  {
    std::lock_guard lock(mutex_);
    job->id = next_id_++;
    job->name = std::move(name);
    job->work = std::move(work);
    job->done = std::move(done);
    queue_.push_back(job);
  }
  wake_.notify_one();
  return job->id;
}

void JobRunner::cancel(int id) {
  std::lock_guard lock(mutex_);
  for (auto& j : running_)
    if (j->id == id) j->progress.cancel();
  auto it = std::find_if(queue_.begin(), queue_.end(), [&](auto& j) { return j->id == id; });
  if (it != queue_.end()) {
    finished_.emplace_back((*it)->done, Status::cancelled());
    queue_.erase(it);
  }
}

void JobRunner::cancel_all() {
  std::vector<int> ids;
  for (const auto& j : jobs()) ids.push_back(j.id);
  for (int id : ids) cancel(id);
}

void JobRunner::worker_loop() {
  for (;;) {
    std::shared_ptr<Job> job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      job = queue_.front();
      queue_.pop_front();
      running_.push_back(job);
    }
    Status status;
    try {
      job->work(job->progress);
      if (job->progress.cancelled()) status = Status::cancelled();
    } catch (const Cancelled&) {
      status = Status::cancelled();
    } catch (const Error& e) {
      status = Status::error(e.code(), e.what());
    } catch (const std::exception& e) {
      status = Status::error(StatusCode::internal, e.what());
    }
    {
      std::lock_guard lock(mutex_);
      running_.erase(std::find(running_.begin(), running_.end(), job));
      finished_.emplace_back(std::move(job->done), std::move(status));
    }
    idle_.notify_all();
  }
}

int JobRunner::poll() {
  std::vector<std::pair<Done, Status>> done;
  {
    std::lock_guard lock(mutex_);
    done.swap(finished_);
  }
  for (auto& [fn, status] : done)
    if (fn) fn(status);
  return int(done.size());
}

void JobRunner::wait_all() {
  {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [&] { return queue_.empty() && running_.empty(); });
  }
  poll();
}

std::vector<JobInfo> JobRunner::jobs() const {
  std::lock_guard lock(mutex_);
  std::vector<JobInfo> out;
  for (auto& j : running_) out.push_back({j->id, j->name, j->progress.fraction(), j->progress.stage(), true});
  for (auto& j : queue_) out.push_back({j->id, j->name, 0.0, {}, false});
  return out;
}

bool JobRunner::busy() const {
  std::lock_guard lock(mutex_);
  return !queue_.empty() || !running_.empty();
}

}  // namespace tessera
