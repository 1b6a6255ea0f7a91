#pragma once
// PNG files with libpng, tuned for flat 2-D frames: zlib level 1 and no row filter by default
// (measured on real frames, docs/benchmarks.md "Rendering").
// Files are written under a temporary name and renamed, so a killed run never leaves half a PNG.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "stringnet/render/image.hpp"

namespace stringnet::render {

enum class PngFilter { none, sub, up, avg, paeth, adaptive };

struct PngOptions {
  int compression_level = 1;  // zlib level 0..9
  PngFilter filter = PngFilter::none;
  bool rle = false;  // zlib strategy Z_RLE instead of the default

  /// libpng's defaults (level 6, adaptive filters), the baseline of the benchmark.
  static PngOptions libpng_defaults() { return {6, PngFilter::adaptive, false}; }
};

/// Encodes `image` as a PNG in memory.
std::vector<std::uint8_t> encode_png(const Image& image, const PngOptions& options = {});

/// Writes `image` to `path` via `path` + ".tmp" and a rename. Throws std::runtime_error.
void write_png(const std::filesystem::path& path, const Image& image,
               const PngOptions& options = {});

/// Reads an 8-bit RGB or RGBA PNG (grey and palette images are expanded to RGB(A)).
Image read_png(const std::filesystem::path& path);

/// Decodes a PNG held in memory (as read_png). Throws std::runtime_error.
Image decode_png(const std::uint8_t* data, std::size_t size);

}  // namespace stringnet::render
