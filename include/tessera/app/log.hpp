#pragma once
// Messages for the log panel; safe to append from job threads.
#include <mutex>
#include <string>
#include <vector>

namespace tessera::app {

enum class LogLevel { info, warning, error };

struct LogEntry {
  LogLevel level;
  std::string text;
};

class Log {
 public:
  void add(LogLevel level, std::string text);
  void info(std::string t) { add(LogLevel::info, std::move(t)); }
  void warning(std::string t) { add(LogLevel::warning, std::move(t)); }
  void error(std::string t) { add(LogLevel::error, std::move(t)); }
  std::vector<LogEntry> entries() const;
  void clear();
  bool echo_to_stderr = false;             // headless and scripted runs print to stderr too
  LogLevel echo_from = LogLevel::warning;  // the least level echoed (scripted GUI runs: info)

 private:
  mutable std::mutex mutex_;
  std::vector<LogEntry> entries_;
};

}  // namespace tessera::app
