// Glyph atlas with FreeType (font.hpp); without FreeType, Font::open returns nullptr.
#include "stringnet/render/font.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <utility>

#if STRINGNET_HAVE_FREETYPE
#include <ft2build.h>
#include FT_FREETYPE_H
#endif

namespace stringnet::render {

std::string default_font_path() {
  if (const char* env = std::getenv("STRINGNET_FONT")) return env;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

#if STRINGNET_HAVE_FREETYPE

namespace {

/// Decodes one UTF-8 sequence at s[i] (advancing i); malformed bytes decode as U+FFFD.
char32_t next_codepoint(std::string_view s, std::size_t& i) {
  const auto b0 = static_cast<unsigned char>(s[i++]);
  if (b0 < 0x80) return b0;
  int extra = b0 >= 0xF0 ? 3 : b0 >= 0xE0 ? 2 : b0 >= 0xC0 ? 1 : -1;
  if (extra < 0) return 0xFFFD;
  char32_t cp = b0 & (0x3F >> extra);
  for (int k = 0; k < extra; ++k) {
    if (i >= s.size() || (static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) return 0xFFFD;
    cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  }
  return cp;
}

class FreeTypeFont final : public Font {
 public:
  FreeTypeFont(FT_Library lib, FT_Face face)
      : lib_(lib), face_(face), atlas_(static_cast<std::size_t>(kInitial) * kInitial, 0) {}
  ~FreeTypeFont() override {
    FT_Done_Face(face_);
    FT_Done_FreeType(lib_);
  }

  TextLayout layout(std::string_view utf8, double size_px) override {
    const int px = std::max(1, static_cast<int>(std::lround(size_px)));
    set_size(px);
    TextLayout out;
    out.ascent = static_cast<int>((face_->size->metrics.ascender + 32) >> 6);
    out.descent = static_cast<int>((-face_->size->metrics.descender + 32) >> 6);
    long pen = 0;  // 26.6 fixed point
    FT_UInt prev = 0;
    for (std::size_t i = 0; i < utf8.size();) {
      const char32_t cp = next_codepoint(utf8, i);
      const FT_UInt index = FT_Get_Char_Index(face_, cp);
      if (prev && index && FT_HAS_KERNING(face_)) {
        FT_Vector k;
        if (FT_Get_Kerning(face_, prev, index, FT_KERNING_DEFAULT, &k) == 0) pen += k.x;
      }
      const Cached* g = glyph(index, px);
      if (g) {
        PlacedGlyph pg;
        pg.x = static_cast<int>((pen + 32) >> 6) + g->left;
        pg.y = -g->top;
        pg.w = g->w;
        pg.h = g->h;
        pg.atlas_x = g->ax;
        pg.atlas_y = g->ay;
        out.glyphs.push_back(pg);
        pen += g->advance;
      }
      prev = index;
    }
    out.advance = static_cast<int>((pen + 32) >> 6);
    return out;
  }

  const std::vector<std::uint8_t>& atlas() const override { return atlas_; }
  int atlas_size() const override { return size_; }
  int atlas_version() const override { return version_; }

 private:
  static constexpr int kInitial = 512;
  static constexpr int kMax = 4096;

  struct Cached {
    int ax = 0, ay = 0, w = 0, h = 0;  // atlas box
    int left = 0, top = 0;             // bitmap offset from the pen on the baseline
    long advance = 0;                  // 26.6
  };

  void set_size(int px) {
    if (px != current_px_) {
      FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(px));
      current_px_ = px;
    }
  }

  const Cached* glyph(FT_UInt index, int px) {
    const auto key = std::make_pair(index, px);
    if (auto it = cache_.find(key); it != cache_.end()) return &it->second;
    // Light hinting: vertical-only grid fitting keeps DejaVu's shapes while snapping stems.
    if (FT_Load_Glyph(face_, index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0) return nullptr;
    const FT_GlyphSlotRec* slot = face_->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    Cached c;
    c.w = static_cast<int>(bm.width);
    c.h = static_cast<int>(bm.rows);
    c.left = slot->bitmap_left;
    c.top = slot->bitmap_top;
    c.advance = slot->advance.x;
    if (c.w > 0 && c.h > 0) {
      if (!place(c.w, c.h, c.ax, c.ay)) return nullptr;
      for (int y = 0; y < c.h; ++y)
        for (int x = 0; x < c.w; ++x)
          atlas_[static_cast<std::size_t>(c.ay + y) * static_cast<std::size_t>(size_) +
                 static_cast<std::size_t>(c.ax + x)] = bm.buffer[y * bm.pitch + x];
      ++version_;
    }
    return &cache_.emplace(key, c).first->second;
  }

  /// Shelf packing with a 1-texel gutter; the atlas doubles (rows copied) when full.
  bool place(int w, int h, int& x, int& y) {
    for (;;) {
      if (shelf_x_ + w + 1 > size_) {
        shelf_y_ += shelf_h_ + 1;
        shelf_x_ = 0;
        shelf_h_ = 0;
      }
      if (shelf_y_ + h + 1 <= size_ && w + 1 <= size_) break;
      if (size_ >= kMax) return false;
      grow();
    }
    x = shelf_x_ + 1;
    y = shelf_y_ + 1;
    shelf_x_ += w + 1;
    shelf_h_ = std::max(shelf_h_, h + 1);
    return true;
  }

  void grow() {
    const int n = size_ * 2;
    std::vector<std::uint8_t> bigger(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0);
    for (int y = 0; y < size_; ++y)
      std::copy_n(atlas_.begin() + static_cast<std::ptrdiff_t>(y) * size_, size_,
                  bigger.begin() + static_cast<std::ptrdiff_t>(y) * n);
    atlas_ = std::move(bigger);
    size_ = n;
    ++version_;
  }

  FT_Library lib_;
  FT_Face face_;
  std::vector<std::uint8_t> atlas_;
  int size_ = kInitial;
  int version_ = 1;
  int shelf_x_ = 0, shelf_y_ = 0, shelf_h_ = 0;
  int current_px_ = 0;
  std::map<std::pair<FT_UInt, int>, Cached> cache_;
};

}  // namespace

std::unique_ptr<Font> Font::open(const std::string& path) {
  FT_Library lib = nullptr;
  if (FT_Init_FreeType(&lib) != 0) return nullptr;
  FT_Face face = nullptr;
  if (FT_New_Face(lib, path.c_str(), 0, &face) != 0) {
    FT_Done_FreeType(lib);
    return nullptr;
  }
  return std::make_unique<FreeTypeFont>(lib, face);
}

#else

std::unique_ptr<Font> Font::open(const std::string&) { return nullptr; }

#endif

}  // namespace stringnet::render
