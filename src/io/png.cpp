#include "tessera/io/png.hpp"

#include <string>

#include <stb_image.h>
#include <stb_image_write.h>

#include "tessera/core/status.hpp"
#include "tessera/io/atomic_file.hpp"

namespace tessera::io {

void write_png(const std::filesystem::path& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0) throw Error(StatusCode::invalid_input, "empty image");
  std::string png;
  auto append = [](void* ctx, void* data, int size) { static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), std::size_t(size)); };
  if (!stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw Error(StatusCode::internal, "PNG encoding failed");
  write_file_atomic(path, png);
}

Image read_png(const std::filesystem::path& path) {
  std::string bytes = read_file(path);
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()), int(bytes.size()), &w, &h, &n, 4);
  if (!data) throw Error(StatusCode::parse_error, path.string() + ": not a readable PNG (" + stbi_failure_reason() + ")");
  Image img(w, h);
  std::copy(data, data + std::size_t(w) * h * 4, img.rgba.begin());
  stbi_image_free(data);
  return img;
}

}  // namespace tessera::io
