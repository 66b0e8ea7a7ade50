#include "tessera/core/status.hpp"

#include <new>

namespace tessera {

const char* to_string(StatusCode code) {
  switch (code) {
    case StatusCode::ok: return "ok";
    case StatusCode::cancelled: return "cancelled";
    case StatusCode::invalid_input: return "invalid input";
    case StatusCode::parse_error: return "parse error";
    case StatusCode::io_error: return "i/o error";
    case StatusCode::unsupported: return "unsupported";
    case StatusCode::internal: return "internal error";
  }
  return "unknown";
}

std::string SourceLocation::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

ParseError::ParseError(SourceLocation where, const std::string& what)
    : Error(StatusCode::parse_error, where.str() + ": " + what), where_(std::move(where)) {}

Status current_exception_status() {
  try {
    throw;
  } catch (const Cancelled&) {
    return Status::cancelled();
  } catch (const Error& e) {
    return Status::error(e.code(), e.what());
  } catch (const std::bad_alloc&) {
    return Status::error(StatusCode::internal, "out of memory");
  } catch (const std::exception& e) {
    return Status::error(StatusCode::internal, e.what());
  } catch (...) {
    return Status::error(StatusCode::internal, "unknown exception");
  }
}

void throw_if_failed(const Status& status) {
  if (status.ok()) return;
  if (status.code == StatusCode::cancelled) throw Cancelled();
  throw Error(status.code, status.message);
}

}  // namespace tessera
