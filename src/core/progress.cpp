#include "tessera/core/progress.hpp"

#include "tessera/core/status.hpp"

namespace tessera {

void Progress::set_stage(std::string stage) {
  std::lock_guard lock(mutex_);
  stage_ = std::move(stage);
}

std::string Progress::stage() const {
  std::lock_guard lock(mutex_);
  return stage_;
}

void Progress::check() const {
  if (cancelled()) throw Cancelled();
}

Progress& Progress::none() {
  // Per thread, so one caller's cancel() can never leak into another's work.
  thread_local Progress p;
  return p;
}

}  // namespace tessera
