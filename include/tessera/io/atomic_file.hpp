#pragma once
// Writing never destroys the original: write a temporary file beside the target, then rename.
// Temporaries are named "<name>.tessera-<pid>-<n>.tmp"; they are removed when the write fails,
// when the process gets SIGINT, SIGTERM or SIGHUP, and, when a run was killed outright, by the
// next write into the same folder (the pid in the name is no longer alive).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <ostream>
#include <span>
#include <string_view>

namespace tessera::io {

/// Calls `write` with a stream to a temporary file in the target's directory, flushes and syncs
/// it and renames it over `path` (keeping an existing file's permission bits). On any failure the
/// temporary is removed, the original is untouched and tessera::Error(io_error) is thrown with the
/// operating system's reason ("No space left on device", "Permission denied", ...).
void write_file_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

/// Reads a whole file through the input policy (regular files only; see input_file.hpp); throws
/// tessera::Error(io_error) naming the file when it cannot.
std::string read_file(const std::filesystem::path& path);

/// Throws Error(invalid_input) when `output` exists and is the same file (same device and inode,
/// so also through symbolic and hard links) as one of `inputs`: "OUT is the input file IN".
void refuse_overwriting_input(const std::filesystem::path& output, std::span<const std::filesystem::path> inputs);

/// Removes temporaries of write_file_atomic in `dir` whose process is gone and that belong to
/// this user; returns how many. write_file_atomic calls it once per folder and process.
std::size_t remove_stale_temps(const std::filesystem::path& dir);

/// True when `name` is a temporary file name of write_file_atomic; `pid` receives its writer.
bool is_atomic_temp_name(std::string_view name, long* pid = nullptr);

}  // namespace tessera::io
