// Visual regression on the full paper run (CDC 2020 §V, assets/scenarios/paper_18v18.json):
// the simulation is stepped to a few times and the frame rendered at 320×180 with the following
// camera and the trails, as `stringnet run --render` would, then compared with golden.hpp.
// A change of the controllers or the physics that moves the agents on screen shows here; so does
// a change of the renderer.
#include <catch2/catch.hpp>

#include "golden.hpp"
#include "skip.hpp"
#include "stringnet/render/rasterizer.hpp"
#include "stringnet/render/scene.hpp"
#include "stringnet/render/trails.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"

using namespace stringnet;
using namespace stringnet::render;

TEST_CASE("golden frames of the paper run at 60, 120 and 200 s", "[render][golden]") {
  if (!Rasterizer::available()) STRINGNET_SKIP("built without OSMesa: golden frames not compared");
  constexpr int kWidth = 320, kHeight = 180;
  const Scenario sc =
      load_scenario_file(std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/paper_18v18.json");
  Simulation sim(sc);
  Rasterizer raster(kWidth, kHeight);
  Camera cam = Camera::from_render_params(sc.render, kWidth, kHeight);
  Trails trails;
  // The camera and the trails see a frame every 0.25 s, as a run rendered at 4 fps.
  double next_frame = 0.0;
  for (double t_golden : {60.0, 120.0, 200.0}) {
    while (sim.time() + 0.5 * sc.dt < t_golden) {
      sim.tick();
      if (sim.time() + 0.5 * sc.dt >= next_frame) {
        const Snapshot s = sim.snapshot();
        cam.update(sc, s);
        trails.push(s);
        next_frame += 0.25;
      }
    }
    REQUIRE_FALSE(sim.finished());
    const Snapshot s = sim.snapshot();
    const std::string name = "paper_t" + std::to_string(static_cast<int>(t_golden));
    INFO("frame " << name);
    golden::check(name, raster.draw(build_draw_list(sc, s, paper_style(), cam, trails)));
  }
}
