#pragma once
#include <filesystem>

#include "tessera/core/image.hpp"

namespace tessera::io {

/// Atomic PNG write (stb_image_write). Throws tessera::Error on failure.
void write_png(const std::filesystem::path& path, const Image& image);
/// Reads any PNG into RGBA. Throws tessera::Error naming the file on failure.
Image read_png(const std::filesystem::path& path);

}  // namespace tessera::io
