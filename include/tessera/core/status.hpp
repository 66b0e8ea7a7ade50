#pragma once
// Status values returned in every ...Result, and the exceptions that parsers and loaders throw.
#include <stdexcept>
#include <string>
#include <type_traits>

namespace tessera {

enum class StatusCode { ok, cancelled, invalid_input, parse_error, io_error, unsupported, internal };

const char* to_string(StatusCode code);

struct Status {
  StatusCode code = StatusCode::ok;
  std::string message;  // empty when ok

  bool ok() const { return code == StatusCode::ok; }
  static Status success() { return {}; }
  static Status cancelled() { return {StatusCode::cancelled, "cancelled"}; }
  static Status error(StatusCode code, std::string message) { return {code, std::move(message)}; }
};

/// Where in a text file something went wrong; line and column are 1-based, 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "file:line:col" (omits unknown parts)
};

/// Base exception: carries a StatusCode so the CLI can map it to an exit status.
class Error : public std::runtime_error {
 public:
  Error(StatusCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  StatusCode code() const { return code_; }

 private:
  StatusCode code_;
};

/// Malformed input: message reads "file:line:col: what was expected".
class ParseError : public Error {
 public:
  ParseError(SourceLocation where, const std::string& what);
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

/// Thrown by Progress::check() when the user cancelled; jobs turn it into Status::cancelled().
class Cancelled : public Error {
 public:
  Cancelled() : Error(StatusCode::cancelled, "cancelled") {}
};

/// The Status of the exception being handled (call inside a catch block): Cancelled gives
/// cancelled, Error its code and message, any other std::exception internal.
Status current_exception_status();

/// Runs `work` (returning void or a Status) and turns what it throws into the Status: the one
/// place an algorithm catches, so every Result carries its Status the same way.
template <class F>
Status capture_status(F&& work) noexcept {
  try {
    if constexpr (std::is_void_v<std::invoke_result_t<F&>>) {
      work();
      return Status::success();
    } else {
      return work();
    }
  } catch (...) {
    return current_exception_status();
  }
}

/// Throws what a failed Status stands for (Cancelled, or Error with its code); nothing when ok.
void throw_if_failed(const Status& status);

}  // namespace tessera
