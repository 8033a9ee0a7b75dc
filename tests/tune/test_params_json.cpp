// SPDX-License-Identifier: MIT
// Tests of the JSON reader and writer of Params (pathctl/tune/params_json.hpp):
// every readable law round-trips every field exactly (double and float),
// fields left out keep their value, and bad files are rejected with a
// message naming the file, the line and the field, leaving the Params
// unchanged. (The cross-check with the Python exporter is
// python/tests/test_tune_robot.py.)
#include <catch2/catch.hpp>

#include <cstdio>
#include <string>
#include <type_traits>

#include "pathctl/pathctl.hpp"
#include "pathctl/tune/params_json.hpp"

using namespace pathctl;

namespace {

// Moves every floating-point field of a structure (nested ones too) to a
// value that is not round (x -> 1.0625 x + 1/1024 for x >= 0, 1.0625 x for
// x < 0), one at a time, keeping each change that leaves the whole Params
// valid (`valid`), so that a field that is not read back shows up.
template <class P, class Valid>
struct Perturb {
  using type = P;
  P& p;
  const Valid& valid;
  int changed{0};
  template <class M>
  void field(const char*, M P::*member, const char*) {
    M& v = p.*member;
    if constexpr (std::is_floating_point<M>::value) {
      const M old = v;
      v = v >= M(0) ? M(1.0625) * v + M(1) / M(1024) : M(1.0625) * v;
      if (valid()) {
        ++changed;
      } else {
        v = old;
      }
    } else if constexpr (!std::is_arithmetic<M>::value && !std::is_enum<M>::value) {
      Perturb<M, Valid> inner{v, valid};
      tune::StructFields<M>::apply(inner);
      changed += inner.changed;
    }
  }
};

template <class Law>
void round_trip(const char* name) {
  INFO(name);
  typename Law::Params p;
  auto valid = [&p] { return p.validate().ok(); };
  Perturb<typename Law::Params, decltype(valid)> perturb{p, valid};
  tune::LawFields<Law>::apply(perturb);
  INFO(perturb.changed << " fields changed");
  CHECK(perturb.changed >= 5);
  const std::string text = tune::params_to_json<Law>(p);
  typename Law::Params q;  // defaults: every field must be replaced
  const tune::ParamsRead r = tune::params_from_json<Law>(text, q, "t.json");
  INFO(r.message);
  REQUIRE(r.ok());
  CHECK(tune::params_to_json<Law>(q) == text);  // every field, bit for bit (shortest round-trip numbers)
  // The changed text is really different from the defaults' (the test can fail).
  CHECK(tune::params_to_json<Law>(typename Law::Params{}) != text);
}

}  // namespace

TEST_CASE("every readable law's Params round-trip through JSON, field for field", "[params_json]") {
  round_trip<Hbz<SkidSteer<double>>>("Hbz");
  round_trip<Slpinl<SkidSteer<double>>>("Slpinl");
  round_trip<Pbr<SkidSteer<double>>>("Pbr");
  round_trip<PurePursuit<SkidSteer<double>>>("PurePursuit");
  round_trip<Slpinl<Unicycle<double>>>("Slpinl (unicycle)");
  round_trip<InputScaling<Unicycle<double>>>("InputScaling (unicycle)");
  round_trip<OrthExp<Omni<double>>>("OrthExp (omni)");
  round_trip<Stanley<Bicycle<double>>>("Stanley");
  round_trip<AckermannPid<Bicycle<double>>>("AckermannPid");
  round_trip<InputScaling<BiSteer<double>>>("InputScaling (bi-steer)");
  round_trip<Hbz<SkidSteer<float>>>("Hbz (float)");
  round_trip<Stanley<Bicycle<float>>>("Stanley (float)");
}

TEST_CASE("fields left out keep their values; enums and nested structures are read", "[params_json]") {
  using L = Stanley<Bicycle<double>>;
  L::Params p;
  p.k_soft = 0.75;
  const tune::ParamsRead r = tune::params_from_json<L>(
      R"({"family": "Stanley", "model": "bicycle", "robot": "gloin",
          "params": {"k": 3.5, "cruise": {"speed": 0.7, "goal": {"tolerance": 0.1}}, "speed_source": "commanded"},
          "tuned": {"k": 3.5}})",
      p, "s.json");
  REQUIRE(r.ok());
  CHECK(p.k == 3.5);
  CHECK(p.cruise.speed == 0.7);
  CHECK(p.cruise.goal.tolerance == 0.1);
  CHECK(p.speed_source == SpeedSource::commanded);
  CHECK(p.k_soft == 0.75);  // not in the file
  CHECK(p.k_heading == L::Params{}.k_heading);
  // A bare object of fields is read the same way.
  L::Params b;
  REQUIRE(tune::params_from_json<L>(R"({"k": 1.5})", b).ok());
  CHECK(b.k == 1.5);
}

TEST_CASE("bad JSON and bad fields give a message naming the file, line and field; Params unchanged",
          "[params_json]") {
  using L = Stanley<Bicycle<double>>;
  struct Bad {
    const char* text;
    const char* message;
  };
  const Bad bad[] = {
      {"{\"family\": \"Stanley\", \"model\": \"bicycle\",\n \"params\": {\"cruise\": {\"speeed\": 1}}}",
       "f.json:2: params.cruise.speeed: not a field of params.cruise (fields: speed, max_lateral_accel, goal, tight_turn)"},
      {"{\"k\": -1}", "f.json: k (Stanley::Params) = -1: must be finite and > 0"},
      {"{\"k\": \"two\"}", "f.json:1: params.k: expected a number"},
      {"{\"speed_source\": \"radar\"}", "f.json:1: params.speed_source: 'radar' is not one of measured, commanded"},
      {"{\"speed_source\": 1}", "f.json:1: params.speed_source: expected one of measured, commanded (a string)"},
      {"{\"cruise\": 1}", "f.json:1: params.cruise: expected an object"},
      {"{\"family\": \"Hbz\", \"model\": \"bicycle\", \"params\": {}}",
       "f.json: 'family' must be \"Stanley\" for these Params (the file has \"Hbz\")"},
      {"{\"family\": \"Stanley\", \"model\": \"skid_steer\", \"params\": {}}",
       "f.json: 'model' must be \"bicycle\" for these Params (the file has \"skid_steer\")"},
      {"{\"family\": \"Stanley\", \"model\": \"bicycle\", \"params\": []}", "f.json:1: params: expected an object"},
      {"{\"k\": 1,\n\n \"k_soft\" 2}", "f.json: line 3: expected ':' after member \"k_soft\""},
      {"{\"k\": 1e999}", "f.json: line 1: a number beyond the range of double"},
      {"{\"k\": 01}", "f.json: line 1: expected ',' or '}' in an object"},
      {"[1, 2]", "f.json: expected a JSON object"},
      {"{\"k\": 1} x", "f.json: line 1: text after the JSON value"},
      {"{\"k\": \"\\q\"}", "f.json: line 1: bad escape \\q in a string"},
      {"", "f.json: line 1: unexpected end of the text"},
  };
  for (const Bad& b : bad) {
    INFO(b.text);
    L::Params p;
    p.k = 2.25;
    const tune::ParamsRead r = tune::params_from_json<L>(b.text, p, "f.json");
    CHECK(r.message == b.message);
    CHECK(p.k == 2.25);  // unchanged
  }
  // Too deep a nesting is refused, not a stack overflow.
  std::string deep(10000, '[');
  L::Params p;
  CHECK(tune::params_from_json<L>("{\"k\": " + deep, p, "f.json").message ==
        "f.json: line 1: nesting deeper than 64 levels");
  // A float field refuses a number beyond float.
  Hbz<SkidSteer<float>>::Params h;
  CHECK(tune::params_from_json<Hbz<SkidSteer<float>>>("{\"v_max\": 1e300}", h, "h.json").message ==
        "h.json:1: params.v_max: beyond the range of the field's type");
  // A file that cannot be opened.
  CHECK(tune::load_params<L>("/nonexistent/dir/p.json", p).message == "/nonexistent/dir/p.json: cannot open the file");
}

TEST_CASE("save_params writes a file that load_params reads back", "[params_json]") {
  using L = AckermannPid<Bicycle<double>>;
  L::Params p;
  p.pid.kp = 0.173;
  p.pid.ki = 4.31;
  p.dead_time = 0.418;
  const std::string path = "test_params_json_ackermann.json";
  REQUIRE(tune::save_params<L>(path, p));
  L::Params q;
  REQUIRE(tune::load_params<L>(path, q).ok());
  CHECK(q.pid.kp == 0.173);
  CHECK(q.pid.ki == 4.31);
  CHECK(q.dead_time == 0.418);
  std::remove(path.c_str());
}
