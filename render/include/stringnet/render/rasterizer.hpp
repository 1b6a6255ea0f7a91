#pragma once
// The rasteriser: draws a draw list into an image on an OSMesa (llvmpipe) context, offscreen,
// with 4× multisampling (a multisample framebuffer resolved by glBlitFramebuffer). Built
// without OSMesa (STRINGNET_RENDER=OFF) it is the null renderer: available() is false and
// draw() returns an image filled with the background colour.
#include <memory>
#include <string>

#include "stringnet/render/draw_list.hpp"
#include "stringnet/render/image.hpp"

namespace stringnet::render {

struct RasterizerOptions {
  int samples = 4;        // MSAA samples (clamped to GL_MAX_SAMPLES; 1 or 0: none)
  int channels = 3;       // of the images produced: 3 (RGB) or 4 (RGBA)
  std::string font_path;  // "" = default_font_path()
  /// Clear and resolve the multisample buffer only where triangles land (mesh.hpp
  /// touched_rects); the frames are the same either way, false is for benchmarking.
  bool resolve_touched_only = true;
};

/// Wall time of the stages of the last draw [ms].
struct RasterTimings {
  double tessellate_ms = 0;  // draw list -> triangles (CPU)
  double raster_ms = 0;      // upload, draw, MSAA resolve, glFinish
  double readback_ms = 0;    // glReadPixels into the image
};

class Rasterizer {
 public:
  /// Creates the context for width × height frames. Throws std::runtime_error when OSMesa
  /// cannot make a context, std::invalid_argument for a bad size.
  Rasterizer(int width, int height, const RasterizerOptions& options = {});
  ~Rasterizer();
  Rasterizer(const Rasterizer&) = delete;
  Rasterizer& operator=(const Rasterizer&) = delete;

  /// Draws `list` (whose view should be width × height) and returns the frame.
  Image draw(const DrawList& list);
  /// Same, into `out` (reusing its buffer).
  void draw(const DrawList& list, Image& out);

  int width() const;
  int height() const;
  int samples() const;  // the MSAA samples in use
  /// "llvmpipe (LLVM 15.0.6, 256 bits); OpenGL 4.5 (Core Profile) Mesa 22.3.6", or "null".
  std::string renderer() const;
  const RasterTimings& last_timings() const;

  /// True when built with OSMesa (a real rasteriser), false for the null renderer.
  static bool available();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stringnet::render
