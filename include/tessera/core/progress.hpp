#pragma once
// Progress + cancel token shared between a long computation (worker thread) and the UI.
#include <atomic>
#include <mutex>
#include <string>

namespace tessera {

class Progress {
 public:
  Progress() = default;
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Worker side: fraction in [0,1]; cheap enough to call per item.
  void report(double fraction) { fraction_.store(fraction, std::memory_order_relaxed); }
  void report(long long done, long long total) { report(total > 0 ? double(done) / double(total) : 0.0); }
  void set_stage(std::string stage);
  /// Throws tessera::Cancelled when cancel() was called; call it between units of work.
  void check() const;
  bool cancelled() const { return cancel_.load(std::memory_order_relaxed); }

  /// UI side.
  void cancel() { cancel_.store(true, std::memory_order_relaxed); }
  double fraction() const { return fraction_.load(std::memory_order_relaxed); }
  std::string stage() const;

  /// A token for callers that do not watch progress (CLI, tests).
  static Progress& none();

 private:
  std::atomic<double> fraction_{0.0};
  std::atomic<bool> cancel_{false};
  mutable std::mutex mutex_;
  std::string stage_;
};

}  // namespace tessera
