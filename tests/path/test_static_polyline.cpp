// SPDX-License-Identifier: MIT
// StaticPolyline (issue 19): a path over fixed inline storage, built without
// the heap, with the same geometry and queries as Polyline; accepted by
// every controller; bad input and a too-small capacity rejected with a
// static message.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>

#include "pathctl/pathctl.hpp"

#include "alloc_counter.hpp"
#include "test_support.hpp"

using namespace pathctl;

namespace {

template <class A, class B>
void require_same_geometry(const A& a, const B& b) {
  REQUIRE(a.size() == b.size());
  REQUIRE(a.id() == b.id());
  REQUIRE(a.length() == b.length());
  for (Index i = 0; i < a.size(); ++i) {
    const auto p = a.vertex(i), q = b.vertex(i);
    REQUIRE(p.x == q.x);
    REQUIRE(p.y == q.y);
    REQUIRE(p.s == q.s);
    REQUIRE(p.theta == q.theta);
    REQUIRE(p.kappa == q.kappa);
    REQUIRE(p.dkappa == q.dkappa);
  }
}

// Projections of a wandering point agree exactly (same code, same data).
template <class A, class B, class S>
void require_same_projections(const A& a, const B& b, S scale) {
  ProjectionHint<S> ha, hb;
  pathctl_test::Rng rng(19);
  for (int k = 0; k < 2000; ++k) {
    const S t = S(k) / S(2000) * a.length();
    const auto on = a.at(t);
    const Vec2<S> p{on.x + scale * S(rng.uniform(-1.0, 1.0)), on.y + scale * S(rng.uniform(-1.0, 1.0))};
    const auto pa = a.project(p, ha), pb = b.project(p, hb);
    REQUIRE(pa.s == pb.s);
    REQUIRE(pa.lateral == pb.lateral);
    REQUIRE(pa.segment == pb.segment);
  }
}

}  // namespace

TEMPLATE_TEST_CASE("StaticPolyline: shapes and smooth_path give the Polyline's geometry exactly", "[static_polyline]",
                   float, double) {
  using S = TestType;
  shapes::ShapeOptions<S> o;
  o.origin = {S(1), S(-2), S(0.4)};
  static StaticPolyline<S, 8192> sp;  // 8192 vertices: too large for the stack in a test
  SECTION("lemniscate, 2 laps") {
    REQUIRE(shapes::lemniscate(sp, S(60), 2, o).ok());
    const auto hp = shapes::lemniscate<S>(S(60), 2, o).value();
    require_same_geometry(sp, hp);
    require_same_projections(sp, hp, S(1.5));
  }
  SECTION("oval, sine, rounded rectangle, u-curve, line, arc") {
    REQUIRE(shapes::oval(sp, S(15), S(5), 2, o).ok());
    require_same_geometry(sp, shapes::oval<S>(S(15), S(5), 2, o).value());
    REQUIRE(shapes::sine(sp, S(1), S(10), S(60), o).ok());
    require_same_geometry(sp, shapes::sine<S>(S(1), S(10), S(60), o).value());
    REQUIRE(shapes::rounded_rectangle(sp, S(12), S(8), S(2), 1, o).ok());
    require_same_geometry(sp, shapes::rounded_rectangle<S>(S(12), S(8), S(2), 1, o).value());
    REQUIRE(shapes::u_curve(sp, S(5), S(2), o).ok());
    require_same_geometry(sp, shapes::u_curve<S>(S(5), S(2), o).value());
    REQUIRE(shapes::line(sp, S(7), o).ok());
    require_same_geometry(sp, shapes::line<S>(S(7), o).value());
    REQUIRE(shapes::arc(sp, S(3), S(-2), o).ok());
    require_same_geometry(sp, shapes::arc<S>(S(3), S(-2), o).value());
  }
  SECTION("smooth_path with a caller workspace; waypoints with assign()") {
    const std::vector<Vec2<S>> w{{0, 0}, {3, 1}, {6, -1}, {6, -1}, {9, 2}, {12, 0}, {15, 3}};
    double work[smooth_path_workspace(7)];
    REQUIRE(smooth_path(sp, w.data(), w.size(), work, smooth_path_workspace(7), S(0.05)).ok());
    const auto hp = smooth_path<S>(w, S(0.05)).value();
    require_same_geometry(sp, hp);
    require_same_projections(sp, hp, S(0.5));
    REQUIRE(sp.assign(w.data(), w.size()).ok());
    require_same_geometry(sp, Polyline<S>::create(w).value());
  }
}

TEST_CASE("StaticPolyline: building and rebuilding allocate nothing", "[static_polyline]") {
  static StaticPolyline<float, 4096> sp;
  const std::vector<Vec2<float>> w{{0, 0}, {3, 1}, {6, -1}, {9, 2}, {12, 0}};
  double work[smooth_path_workspace(5)];
  std::vector<PathSample<float>> samples;
  for (int i = 0; i < 500; ++i) samples.push_back({0.1f * float(i), std::sin(0.1f * float(i)), 0.f, 0.f, 0.f});
  g_allocations = 0;
  g_counting = true;
  int ok = 0;
  for (int round = 0; round < 3; ++round) {
    ok += shapes::lemniscate(sp, 40.0f, 2).ok();
    ok += shapes::oval(sp, 10.0f, 3.0f, 2).ok();
    ok += shapes::sine(sp, 1.0f, 8.0f, 30.0f).ok();
    ok += smooth_path(sp, w.data(), w.size(), work, smooth_path_workspace(5), 0.05f).ok();
    ok += sp.assign(w.data(), w.size()).ok();
    ok += sp.assign_samples(samples.data(), samples.size()).ok();
    ok += sp.rebuild(samples.data(), samples.size()) == Status::ok;
    ProjectionHint<float> h;
    ok += sp.project({1.0f, 0.5f}, h).distance >= 0.0f;
  }
  g_counting = false;
  CHECK(ok == 24);
  CHECK(g_allocations == 0);
}

TEST_CASE("StaticPolyline: a too-small capacity and bad input give a status and a static message",
          "[static_polyline]") {
  StaticPolyline<double, 16> sp;
  std::vector<Vec2<double>> w;
  for (int i = 0; i < 17; ++i) w.push_back({double(i), 0.0});
  const BuildStatus over = sp.assign(w.data(), w.size());
  CHECK(over.status == Status::capacity_exceeded);
  CHECK(std::strstr(over.message, "capacity") != nullptr);
  CHECK(sp.empty());
  CHECK(sp.size() == 0);
  // Exactly the capacity fits.
  CHECK(sp.assign(w.data(), 16).ok());
  CHECK(sp.size() == 16);
  CHECK(sp.length() == Approx(15.0));
  // A generator that overflows the storage: capacity_exceeded, path empty.
  const BuildStatus lem = shapes::lemniscate(sp, 40.0, 1);
  CHECK(lem.status == Status::capacity_exceeded);
  CHECK(sp.empty());
  // Bad shape parameters: the shape's own message.
  const BuildStatus bad_shape = shapes::oval(sp, 10.0, -1.0);
  CHECK(bad_shape.status == Status::invalid_params);
  CHECK(std::strstr(bad_shape.message, "oval") != nullptr);
  // Non-finite waypoint: its index.
  w[5].y = std::nan("");
  const BuildStatus nan = sp.assign(w.data(), 10);
  CHECK(nan.status == Status::invalid_input);
  CHECK(nan.index == 5);
  CHECK(sp.empty());
  // Empty and degenerate input.
  CHECK(sp.assign(w.data(), 0).status == Status::empty_path);
  const std::vector<Vec2<double>> same{{1, 1}, {1, 1}, {1, 1}};
  CHECK(sp.assign(same.data(), same.size()).status == Status::degenerate_path);
  // smooth_path with a workspace too small.
  double work[4];
  CHECK(smooth_path(sp, w.data(), 4, work, 4).status == Status::capacity_exceeded);
  // The heap Polyline keeps its detailed messages from the same checks.
  w[5].y = 0.0;
  w[3].x = std::numeric_limits<double>::infinity();
  const auto r = Polyline<double>::create(w);
  REQUIRE(!r.ok());
  CHECK(r.message() == "waypoint 3 is not finite");
}

TEMPLATE_TEST_CASE("StaticPolyline: every controller drives the same commands on it as on a Polyline",
                   "[static_polyline]", float, double) {
  using S = TestType;
  const auto hp = shapes::lemniscate<S>(S(40), 1).value();
  static StaticPolyline<S, 1024> sp;
  REQUIRE(shapes::lemniscate(sp, S(40), 1).ok());
  auto same_trace = [&](const auto& law, const auto& model) {
    using Law = std::decay_t<decltype(law)>;
    typename Law::State a{}, b{};
    auto x = model.make_state(Pose2<S>{S(0.2), S(-0.3), S(-0.6)});
    for (int k = 0; k < 800; ++k) {
      Observation<S> o;
      o.dt = S(0.02);  // [s]
      o.pose = x.pose;
      o.steering = steering_of(x);
      const auto oa = law(o, hp, a);
      const auto ob = law(o, sp, b);
      REQUIRE(oa.status == ob.status);
      REQUIRE(oa.command.to_array() == ob.command.to_array());
      x = model.integrate(x, oa.command, o.dt);
    }
  };
  const SkidSteer<S> skid = pathctl_test::robot_with<SkidSteer<S>>(IcrParams<S>::grass());
  same_trace(Hbz<SkidSteer<S>>(skid), skid);
  same_trace(HbzDynamic<SkidSteer<S>>(skid), skid);
  same_trace(Slpinl<SkidSteer<S>>(skid), skid);
  same_trace(Pbr<SkidSteer<S>>(skid), skid);
  const Unicycle<S> uni = pathctl_test::robot<Unicycle<S>>();
  same_trace(PurePursuit<Unicycle<S>>(uni), uni);
  same_trace(InputScaling<Unicycle<S>>(uni), uni);
  same_trace(OrthExp<Unicycle<S>>(uni), uni);
  const Bicycle<S> car = pathctl_test::robot<Bicycle<S>>();
  same_trace(Stanley<Bicycle<S>>(car), car);
  same_trace(AckermannPid<Bicycle<S>>(car), car);
  same_trace(PurePursuit<Bicycle<S>>(car), car);
}
