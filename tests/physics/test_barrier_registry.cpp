// The barrier-model registry (barrier_model.hpp): the built-ins under their handles and names, a
// program's own model registered by name and attached through the World.
#include <catch2/catch.hpp>

#include <memory>

#include "scene.hpp"
#include "stringnet/model/names.hpp"
#include "stringnet/physics/barrier_model.hpp"

using namespace stringnet;
using namespace stringnet::physics;
using namespace stringnet::physics::test;

namespace {

// A barrier with no body: the distance joint ‖r_a − r_b‖ ≤ R̄_s alone (attackers pass).
class LimitOnly final : public Barrier {
 public:
  explicit LimitOnly(const BarrierSite& site) : a_(site.a), b_(site.b) {
    b2DistanceJointDef jd;
    jd.Initialize(site.a, site.b, site.a->GetPosition(), site.b->GetPosition());
    jd.minLength = 0.0f;
    jd.maxLength = static_cast<float>(site.def.max_length);
    limit_ = site.world.CreateJoint(&jd);
  }
  double tension(float inv_h) const override {
    return static_cast<double>(limit_->GetReactionForce(inv_h).Length());
  }
  std::vector<Vec2> polyline() const override {
    return {from_b2(a_->GetPosition()), from_b2(b_->GetPosition())};
  }
  std::vector<Vec2> polyline_velocities() const override {
    return {from_b2(a_->GetLinearVelocity()), from_b2(b_->GetLinearVelocity())};
  }
  std::vector<const b2Body*> bodies() const override { return {}; }
  void destroy(b2World& world) override {
    world.DestroyJoint(limit_);
    ++destroyed;
  }
  static inline int destroyed = 0;

 private:
  b2Body* a_;
  b2Body* b_;
  b2Joint* limit_ = nullptr;
};

}  // namespace

TEST_CASE("the built-in barrier models are the registry's first rows", "[physics][barrier]") {
  const std::vector<std::string> names = barrier_model_names();
  REQUIRE(names.size() >= Names<BarrierModel>::table.size());
  for (std::size_t k = 0; k < Names<BarrierModel>::table.size(); ++k) {
    const auto& row = Names<BarrierModel>::table[k];
    CHECK(names[k] == row.name);
    CHECK(find_barrier_model(row.name) == row.value);
    CHECK(barrier_model_name(row.value) == row.name);
    CHECK(row.value.index == static_cast<int>(k));
  }
  CHECK(has_collision_rod(BarrierModel::ideal));
  CHECK(has_spring(BarrierModel::elastic));
  CHECK(is_link_chain(BarrierModel::rope));
  CHECK_FALSE(find_barrier_model("no such model"));
  CHECK(barrier_model_names_list().rfind("ideal | elastic | rope", 0) == 0);
}

TEST_CASE("a program's barrier model is registered by name and attached", "[physics][barrier]") {
  const auto build = [](const BarrierSite& site) { return std::make_unique<LimitOnly>(site); };
  const std::optional<BarrierModel> model = register_barrier_model("limit_only", {}, build);
  REQUIRE(model);
  CHECK(model->index >= static_cast<int>(Names<BarrierModel>::table.size()));
  CHECK(find_barrier_model("limit_only") == model);
  CHECK(barrier_model_name(*model) == "limit_only");
  CHECK_FALSE(register_barrier_model("limit_only", {}, build));  // the name is taken
  CHECK_FALSE(register_barrier_model("rope", {}, build));
  CHECK_FALSE(register_barrier_model("no_factory", {}, nullptr));
  CHECK_FALSE(has_collision_rod(*model));

  World w(world_def());
  const int a = w.add_disc(defender({0.0, 0.0}));
  const int b = w.add_disc(defender({30.0, 0.0}, {0.0, 0.0}));
  StringDef sd;
  sd.a = a;
  sd.b = b;
  sd.max_length = 20.0;  // the ends start 10 m too far apart: the joint pulls them in
  sd.model = *model;
  const int s = w.attach_string(sd);
  CHECK(w.string_polyline(s).size() == 2);
  CHECK(w.string_length(s) == Approx(30.0));
  for (int k = 0; k < 200; ++k) w.step();
  CHECK(w.string_length(s) <= 20.0 * 1.01);
  CHECK(w.string_tension(s) >= 0.0);
  const int before = LimitOnly::destroyed;
  w.cut_string(s);
  CHECK(LimitOnly::destroyed == before + 1);
  CHECK_FALSE(w.has_string(s));
}
