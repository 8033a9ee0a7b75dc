// SPDX-License-Identifier: MIT
// Issue 39.1: re-acquisition keeps the place (ProjectionParams::keep_place,
// the default; see docs/concepts.md "Projection"). On courses whose far parts
// pass 1.2-1.5 m from each other (a near-closed loop whose end runs beside
// its start, a spiral, a hairpin), a point driven along the path at dt 0.02
// and 0.1 s is pushed towards the other pass, far enough that the windowed
// match is beyond reacquire_distance and the other pass is nearer by more
// than reacquire_margin (before the fix: an immediate jump of the progress),
// for less than jump_travel of motion after the step aside, where the
// other pass is more than jump_reach ahead or behind. Required at every step: no backward
// jump; no forward jump beyond the window unless flagged (reacquired); after
// a push the progress is the place the point drives at, not the other pass.
// A point that stays on the other pass is re-acquired there, flagged, once
// it has moved jump_travel.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;

namespace {

template <class S>
void arc_points(std::vector<Vec2<S>>& w, double cx, double cy, double r, double a0, double a1, double step) {
  const int n = std::max(2, int(std::ceil(std::abs(a1 - a0) * r / step)));
  for (int i = 1; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    w.push_back({S(cx + r * std::cos(a)), S(cy + r * std::sin(a))});
  }
}

template <class S>
void line_points(std::vector<Vec2<S>>& w, double x1, double y1, double step) {
  const Vec2<S> a = w.back();
  const double len = std::hypot(x1 - double(a.x), y1 - double(a.y));
  const int n = std::max(1, int(std::ceil(len / step)));
  for (int i = 1; i <= n; ++i) {
    w.push_back({S(double(a.x) + (x1 - double(a.x)) * i / n), S(double(a.y) + (y1 - double(a.y)) * i / n)});
  }
}

// A 75 m loop whose last 6 m run east 1.5 m beside its first 6 m.
template <class S>
Polyline<S> near_closed_loop() {
  std::vector<Vec2<S>> w{{S(0), S(0)}};
  line_points(w, 20, 0, 0.05);
  arc_points(w, 20, 5, 5, -M_PI / 2, M_PI / 2, 0.05);
  line_points(w, 0, 10, 0.05);
  arc_points(w, 0, 5.75, 4.25, M_PI / 2, 3 * M_PI / 2, 0.05);
  line_points(w, 6, 1.5, 0.05);
  return Polyline<S>::create(w).value();
}

// Three turns of an Archimedean spiral, 1.2 m between the turns.
template <class S>
Polyline<S> spiral() {
  std::vector<Vec2<S>> w;
  const double a = 1.2 / (2 * M_PI);
  for (double th = 0; th <= 6 * M_PI; th += 0.01) {
    const double r = 3.0 + a * th;
    w.push_back({S(r * std::cos(th)), S(r * std::sin(th))});
  }
  return Polyline<S>::create(w).value();
}

// 20 m out, a U-turn of radius 0.6 m, 20 m back 1.2 m beside.
template <class S>
Polyline<S> hairpin() {
  std::vector<Vec2<S>> w{{S(0), S(0)}};
  line_points(w, 20, 0, 0.05);
  arc_points(w, 20, 0.6, 0.6, -M_PI / 2, M_PI / 2, 0.02);
  line_points(w, 0, 1.2, 0.05);
  return Polyline<S>::create(w).value();
}

struct Counts {
  int pushes{0}, kept{0}, flagged_jumps{0};
};

// Drive `path` at `speed` [m/s] with period `dt` [s] and pushes towards the
// other pass; check every step (see the top of the file).
template <class S>
Counts drive(const Polyline<S>& path, double speed, double dt, Rng& rng, const std::string& name) {
  ProjectionParams<S> prm;
  prm.keep_place = true;
  ProjectionHint<S> hint;
  Counts n;
  double s_true = 0.5;
  double push = 0, push_left = 0;  // lateral offset of the push [m], travel left [m]
  double calm = 0;                  // travel since the last push ended [m] (pushes are 1 m apart at least)
  double prev_s = -1;
  Vec2<S> prev_p{};
  const double end = double(path.length()) - 3.0;
  int k = 0;
  while (s_true < end && k < 200000) {
    ++k;
    s_true += speed * dt;
    const PathPoint<S> q = path.at(S(s_true));
    // Start a push now and then, towards whichever side has another pass
    // that the robot cannot have reached: more than jump_reach ahead, or
    // behind (a nearer pass ahead is a cut turn, taken at once).
    calm += push_left > 0 ? 0.0 : speed * dt;
    if (push_left <= 0 && calm > 1.0 && rng.uniform(0.0, 1.0) < dt / 2.0) {
      for (const double side : {1.15, -1.15}) {
        const Vec2<S> x{S(double(q.x) - side * std::sin(double(q.theta))),
                        S(double(q.y) + side * std::cos(double(q.theta)))};
        const double ahead = double(path.project_global(x).s) - s_true;
        // (On a way back the lead shrinks by twice the travel: 4 m spare.)
        if (ahead > double(prm.jump_reach) + 4.0 || ahead < -4.0) {
          push = side;
          // With the 1.15 m step aside and the wider radius outside a turn
          // (up to 1.4x), less motion than jump_travel (3 m).
          push_left = rng.uniform(0.5, 1.0);
          ++n.pushes;
          break;
        }
      }
    }
    const double d = push_left > 0 ? push : 0.05 * std::sin(0.7 * k * dt);
    if (push_left > 0) push_left -= speed * dt;
    const Vec2<S> p{S(double(q.x) - d * std::sin(double(q.theta))), S(double(q.y) + d * std::cos(double(q.theta)))};
    const Projection<S> r = path.project(p, hint, prm);
    INFO(name << " dt " << dt << " v " << speed << " step " << k << " s_true " << s_true << " push " << d
              << " -> s " << r.s << " (before " << prev_s << "), reacquired " << r.reacquired);
    REQUIRE(r.valid);
    if (prev_s >= 0) {
      const double moved = std::hypot(double(p.x - prev_p.x), double(p.y - prev_p.y));
      // No backward jump (the window may go back window_back).
      REQUIRE(double(r.s) >= prev_s - double(prm.window_back) - 1e-3);
      // No forward jump beyond the window without the flag.
      if (double(r.s) > prev_s + double(prm.window_ahead) + double(prm.motion_gain) * moved + 1e-3) {
        REQUIRE(r.reacquired);
        ++n.flagged_jumps;
      }
    }
    // The place is kept: after a push the progress is where the point drives.
    if (push_left <= 0 && push != 0) {
      ++n.kept;
      push = 0;
      calm = 0;
    }
    if (push == 0) {
      REQUIRE(std::abs(double(r.s) - s_true) < 1.0);
    }
    prev_s = double(r.s);
    prev_p = p;
  }
  return n;
}

// Put the point on the other pass for good: re-acquired there, flagged,
// once it has moved jump_travel after the step aside, not before.
template <class S>
void stays_on_other_pass(const Polyline<S>& path, double s0, double side, double dt) {
  ProjectionParams<S> prm;
  prm.keep_place = true;
  ProjectionHint<S> hint = path.hint_at(S(s0));
  const PathPoint<S> q0 = path.at(S(s0));
  const Vec2<S> x0{S(double(q0.x) - side * std::sin(double(q0.theta))),
                   S(double(q0.y) + side * std::cos(double(q0.theta)))};
  const double s_other = double(path.project_global(x0).s);
  REQUIRE(std::abs(s_other - s0) > 4.0);
  double travelled = 0, s = s0;
  bool jumped = false;
  for (int k = 0; k < 400 && !jumped; ++k) {
    const PathPoint<S> q = path.at(S(s));
    const Vec2<S> p{S(double(q.x) - side * std::sin(double(q.theta))),
                    S(double(q.y) + side * std::cos(double(q.theta)))};
    const Projection<S> r = path.project(p, hint, prm);
    // The point's motion after the step aside onto the other pass (which
    // does not count: a localisation jump is no travel).
    travelled += k == 0 ? 0.0 : 1.0 * dt;
    if (r.reacquired) {
      jumped = true;
      INFO("moved " << travelled << " m, s " << r.s << ", the other pass at " << s_other);
      CHECK(travelled >= double(prm.jump_travel) - 0.01);
      CHECK(travelled <= double(prm.jump_travel) + 1.0 * dt + 0.01);
      CHECK(std::abs(double(r.s - path.project_global(p).s)) < 0.05);  // onto the pass it is on
    }
    s += 1.0 * dt;
  }
  CHECK(jumped);
}

}  // namespace

TEMPLATE_TEST_CASE("Issue 39: a pushed robot keeps its progress; a far pass needs jump_travel; never backwards",
                   "[path][reacquire][issue39]", float, double) {
  using S = TestType;
  Rng rng(39);
  const struct {
    const char* name;
    Polyline<S> path;
  } courses[] = {{"near_closed_loop", near_closed_loop<S>()}, {"spiral", spiral<S>()}, {"hairpin", hairpin<S>()}};
  int pushes = 0, kept = 0;
  for (const auto& c : courses) {
    for (const double dt : {0.02, 0.1}) {
      for (const double v : {0.5, 1.0, 3.0}) {
        const Counts n = drive(c.path, v, dt, rng, c.name);
        pushes += n.pushes;
        kept += n.kept;
      }
    }
  }
  INFO("pushes " << pushes << ", places kept " << kept);
  CHECK(pushes >= 30);  // the pushes do happen (each forced a jump before issue 39)
  CHECK(kept >= pushes - 18);
  // A localisation jump onto the other pass is taken once the point has
  // moved jump_travel there, with the flag.
  stays_on_other_pass(near_closed_loop<S>(), 2.0, 1.5, 0.02);
  stays_on_other_pass(near_closed_loop<S>(), 2.0, 1.5, 0.1);
  stays_on_other_pass(hairpin<S>(), 5.0, 1.2, 0.1);
  // A pass within jump_reach ahead (a cut turn: the hairpin's way back near
  // the turn) is taken at once, flagged.
  ProjectionParams<S> keep;
  keep.keep_place = true;
  {
    const auto hp = hairpin<S>();
    ProjectionHint<S> h = hp.hint_at(S(17));
    const Projection<S> r = hp.project({S(17.5), S(1.2)}, h, keep);
    CHECK(r.reacquired);
    CHECK(std::abs(double(r.s) - double(hp.project_global({S(17.5), S(1.2)}).s)) < 0.05);
  }
  // Farther than jump_distance from its window: taken at once.
  const auto oval = shapes::oval<S>(S(20), S(5), 1).value();
  ProjectionHint<S> hint;
  (void)oval.project({S(0), S(0)}, hint);
  const Projection<S> pr = oval.project(oval.at(oval.length() / 2).position(), hint, keep);
  CHECK(pr.reacquired);
  CHECK(std::abs(double(pr.s - oval.length() / 2)) < 0.05);
  // keep_place false (the behaviour before issue 39): the push onto the
  // near-closed loop's end is taken at once, 69 m ahead, flagged. The
  // default keeps the place.
  {
    const auto loop = near_closed_loop<S>();
    ProjectionParams<S> jump;
    jump.keep_place = false;
    ProjectionHint<S> h = loop.hint_at(S(3));
    const Projection<S> r = loop.project({S(3.05), S(1.15)}, h, jump);
    CHECK(r.reacquired);
    CHECK(double(r.s) > 70.0);
    ProjectionHint<S> k = loop.hint_at(S(3));
    const Projection<S> stay = loop.project({S(3.05), S(1.15)}, k, keep);
    CHECK_FALSE(stay.reacquired);
    CHECK(std::abs(double(stay.s) - 3.05) < 0.05);
    ProjectionHint<S> d = loop.hint_at(S(3));
    const Projection<S> by_default = loop.project({S(3.05), S(1.15)}, d);
    CHECK_FALSE(by_default.reacquired);
    CHECK(std::abs(double(by_default.s) - 3.05) < 0.05);
  }
}
