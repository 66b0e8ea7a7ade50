#pragma once
// Shared body of the io/dti libFuzzer targets: the readers take a path, so the input goes
// through a file of this process with the format's ending. Any exception other than
// tessera::Error, a sanitizer report, a timeout or a broken invariant (__builtin_trap) is a bug;
// tests/unit/dti_io/fuzz_corpus_test.cpp replays the corpora through the normal build.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.hpp"
#include "tessera/core/status.hpp"

namespace tessera::fuzz {

template <class Read>
void dti_file(const std::uint8_t* data, std::size_t size, const char* ext, Read&& read) {
  const auto path = input_file(data, size, "tessera-fuzz-dti-", ext);
  if (!path) return;
  try {
    read(*path);
  } catch (const Error&) {
  }
}

}  // namespace tessera::fuzz
