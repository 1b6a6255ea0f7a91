// Visual regression: the hand-built scenes rendered at 320×180 against assets/golden/*.png,
// compared by golden.hpp (tolerances, diff images, STRINGNET_UPDATE_GOLDEN=1).
#include <catch2/catch.hpp>

#include "golden.hpp"
#include "scenes.hpp"
#include "skip.hpp"
#include "stringnet/render/rasterizer.hpp"
#include "stringnet/render/scene.hpp"

using namespace stringnet;
using namespace stringnet::render;

namespace {
constexpr int kWidth = 320, kHeight = 180;
}  // namespace

TEST_CASE("golden frames of the paper scenes", "[render][golden]") {
  if (!Rasterizer::available()) STRINGNET_SKIP("built without OSMesa: golden frames not compared");
  Rasterizer raster(kWidth, kHeight);
  for (const scenes::Scene& sc : scenes::golden_scenes()) {
    SECTION(sc.name) {
      Camera cam = Camera::from_render_params(sc.scenario.render, kWidth, kHeight);
      cam.update(sc.scenario, sc.snapshot);
      golden::check(sc.name, raster.draw(build_draw_list(sc.scenario, sc.snapshot, paper_style(),
                                                         cam, scenes::trails_of(sc))));
    }
  }
}
