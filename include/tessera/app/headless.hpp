#pragma once
// Headless rendering of a session or files through the same Workbench::render the GUI calls.
#include <filesystem>
#include <optional>
#include <vector>

#include "tessera/core/image.hpp"
#include "tessera/render/context.hpp"

namespace tessera::app {

class Workbench;

struct HeadlessOptions {
  int width = 0, height = 0;                     // 0: the session's viewport size
  std::optional<render::Backend> backend;        // egl, osmesa; default egl then osmesa
};

/// Renders a session file to an image. Throws tessera::Error with a one-line message on failure.
Image render_session(const std::filesystem::path& session, const HeadlessOptions& options = {});

struct BenchResult {
  int frames = 0;
  double first_frame_ms = 0;  // includes the GPU upload
  double ms_per_frame = 0;    // mean over the frames after the first (glFinish each)
  std::string device;
};

/// Renders `frames` frames of a loaded workbench, rotating the camera a little each frame; with
/// `play`, each molecule's trajectory also steps to its next frame (layers rebuild as in playback).
BenchResult bench_render(Workbench& wb, int width, int height, int frames, std::optional<render::Backend> backend, bool play = false);

}  // namespace tessera::app
