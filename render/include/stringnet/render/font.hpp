#pragma once
// Text for the rasteriser: FreeType rasterises glyphs (hinted, anti-aliased) into a one-channel
// atlas on first use; layout gives pixel-aligned glyph boxes (with kerning) for textured quads.
// Without FreeType (STRINGNET_RENDER=OFF) Font::open returns nullptr and text is not drawn.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace stringnet::render {

/// The font used when none is given: DejaVu Sans (Debian fonts-dejavu-core).
std::string default_font_path();

/// One glyph placed by layout: its box in pixels relative to the pen origin on the baseline
/// (y down), and its box in the atlas.
struct PlacedGlyph {
  int x = 0, y = 0, w = 0, h = 0;  // quad [px], relative to the text origin
  int atlas_x = 0, atlas_y = 0;    // top-left texel of the glyph in the atlas
};

struct TextLayout {
  std::vector<PlacedGlyph> glyphs;
  int advance = 0;  // pen advance of the whole line [px]
  int ascent = 0;   // of the font at this size [px, > 0]
  int descent = 0;  // [px, > 0]
};

class Font {
 public:
  /// Opens a TrueType/OpenType font; nullptr when it cannot be read (or without FreeType).
  static std::unique_ptr<Font> open(const std::string& path);
  virtual ~Font() = default;

  /// Lays out one line of UTF-8 text at `size_px` (rounded to whole pixels), rasterising
  /// missing glyphs into the atlas.
  virtual TextLayout layout(std::string_view utf8, double size_px) = 0;
  /// The atlas: atlas_size() × atlas_size() coverage bytes, row 0 first.
  virtual const std::vector<std::uint8_t>& atlas() const = 0;
  virtual int atlas_size() const = 0;
  /// Incremented whenever glyphs are added (the rasteriser re-uploads the texture).
  virtual int atlas_version() const = 0;
};

}  // namespace stringnet::render
