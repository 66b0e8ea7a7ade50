#include "tessera/app/log.hpp"

#include <cstdio>

namespace tessera::app {

void Log::add(LogLevel level, std::string text) {
  if (echo_to_stderr && int(level) >= int(echo_from))
    std::fprintf(stderr, "tessera: %s%s\n", level == LogLevel::error ? "error: " : level == LogLevel::warning ? "warning: " : "", text.c_str());
  std::lock_guard lock(mutex_);
  entries_.push_back({level, std::move(text)});
  if (entries_.size() > 5000) entries_.erase(entries_.begin(), entries_.begin() + 1000);
}

std::vector<LogEntry> Log::entries() const {
  std::lock_guard lock(mutex_);
  return entries_;
}

void Log::clear() {
  std::lock_guard lock(mutex_);
  entries_.clear();
}

}  // namespace tessera::app
