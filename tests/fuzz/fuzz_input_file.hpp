#pragma once
// Readers that take a path get the fuzz input through a file of this process with the format's
// ending (one per process: libFuzzer runs inputs one after another).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

namespace tessera::fuzz {

/// The input written to <tmp>/<prefix><pid><ext>; empty when the file cannot be written.
inline std::optional<std::filesystem::path> input_file(const std::uint8_t* data, std::size_t size, const char* prefix, const char* ext) {
  std::string name(prefix);
  name.append(std::to_string(::getpid())).append(ext);
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return std::nullopt;
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

}  // namespace tessera::fuzz
