// `stringnet doctor [--out DIR]` (docs/cli.md): what this machine has for runs,
// frames, videos and plots, and what is missing with the Debian package that brings it. One line
// per check; exit status 0 when everything is there, 1 otherwise.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "program.hpp"
#include "stringnet/controllers/versions.hpp"
#include "stringnet/render/font.hpp"
#include "stringnet/render/frame_sink.hpp"
#include "stringnet/render/png_io.hpp"
#include "stringnet/render/rasterizer.hpp"
#include "stringnet/sandbox/cli.hpp"

namespace stringnet::cli {
namespace {

namespace fs = std::filesystem;

struct Check {
  std::string what;
  bool ok = false;
  std::string detail;   // the version found, or why it is missing
  std::string package;  // the Debian package that brings it (shown when missing)
};

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

Check check_osmesa() {
  Check c{"OSMesa context", false, "", "libosmesa6 (build: libosmesa6-dev)"};
  if (!render::Rasterizer::available()) {
    c.detail = "built without OSMesa (STRINGNET_RENDER=OFF): no frames";
    return c;
  }
  try {
    const render::Rasterizer raster(64, 64);
    c.ok = true;
    c.detail = raster.renderer();
  } catch (const std::exception& e) {
    c.detail = e.what();
  }
  return c;
}

Check check_font() {
  Check c{"font", false, render::default_font_path(), "fonts-dejavu-core"};
  if (!render::Rasterizer::available()) {
    c.detail = "built without FreeType (STRINGNET_RENDER=OFF): no text in frames";
    c.package = "libfreetype6 (build: libfreetype-dev)";
    return c;
  }
  c.ok = render::Font::open(c.detail) != nullptr;
  if (!c.ok) c.detail += " cannot be opened (STRINGNET_FONT overrides the path)";
  return c;
}

/// A frame encoded as PNG decodes to the same pixels (in memory).
Check check_png() {
  Check c{"PNG writing", false, "", "libpng16-16"};
  try {
    render::Image img(8, 4, 3);
    for (std::size_t i = 0; i < img.pixels.size(); ++i)
      img.pixels[i] = static_cast<std::uint8_t>(37 * i);
    const std::vector<std::uint8_t> png = render::encode_png(img);
    c.ok = render::decode_png(png.data(), png.size()) == img;
    c.detail = c.ok ? "an 8x4 frame encoded and decoded (libpng)"
                    : "a frame encoded and decoded comes back different";
  } catch (const std::exception& e) {
    c.detail = e.what();
  }
  return c;
}

/// A file can be written in the output folder (made if missing, and then removed again).
Check check_output(const fs::path& out) {
  Check c{"output folder", false, out.string(), ""};
  std::error_code ec;
  const bool created = fs::create_directories(out, ec);
  const fs::path probe = out / ".stringnet-doctor";
  {
    std::ofstream f(probe);
    f << "probe\n";
    c.ok = static_cast<bool>(f.flush());
  }
  c.detail += c.ok ? " is writable" : " is not writable (choose another with --out)";
  fs::remove(probe, ec);
  if (created) fs::remove(out, ec);
  return c;
}

Check check_ffmpeg() {
  Check c{"ffmpeg", false, "not on PATH: frames are written, no video.mp4", "ffmpeg"};
  if (!render::ffmpeg_available()) return c;
  const ProgramResult r = run_program({"ffmpeg", "-hide_banner", "-version"}, true);
  c.ok = r.started && r.status == 0;
  const std::string line = first_line(r.output);
  c.detail = c.ok ? line.substr(0, line.find(" Copyright")) : "ffmpeg -version failed";
  return c;
}

Check check_matplotlib() {
  Check c{"matplotlib", false, "", "python3-matplotlib"};
  const ProgramResult r = run_program(
      {kDebianPython, "-c", "import matplotlib; print('matplotlib', matplotlib.__version__)"},
      true);
  c.ok = r.started && r.status == 0;
  c.detail = !r.started ? std::string(kDebianPython) + " not found (stringnet plot needs it)"
             : c.ok
                 ? first_line(r.output) + " (" + kDebianPython + ")"
                 : std::string("not importable by ") + kDebianPython + " (stringnet plot needs it)";
  if (!r.started) c.package = "python3 python3-matplotlib";
  return c;
}

int do_doctor(const std::string& out) {
  const std::vector<Check> checks = {
      check_osmesa(),    check_font(),
      check_png(),       check_output(out),
      check_ffmpeg(),    {"GLPK", true, std::string("GLPK ") + glpk_version() + " (linked)", ""},
      check_matplotlib()};
  int missing = 0;
  for (const Check& c : checks) {
    std::printf("%-8s %-15s %s", c.ok ? "ok" : "MISSING", c.what.c_str(), c.detail.c_str());
    if (!c.ok && !c.package.empty())
      std::printf(" [Debian: apt-get install %s]", c.package.c_str());
    std::printf("\n");
    missing += !c.ok;
  }
  if (missing)
    std::printf("stringnet doctor: %d of %zu checks failed\n", missing, checks.size());
  else
    std::printf("stringnet doctor: all %zu checks passed\n", checks.size());
  return missing ? 1 : 0;
}

}  // namespace

void register_doctor(CLI::App& app, int& status) {
  auto out = std::make_shared<std::string>("out");
  CLI::App* sub = app.add_subcommand(
      "doctor", "Check OSMesa, PNG, the font, ffmpeg, GLPK, matplotlib and the output folder");
  sub->add_option("--out", *out, "the output folder to check (default out)");
  sub->callback([out, &status] { status = do_doctor(*out); });
}

}  // namespace stringnet::cli
