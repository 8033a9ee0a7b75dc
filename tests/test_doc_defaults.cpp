// SPDX-License-Identifier: MIT
// Docs drift (issue 14.3): every parameter default that a table in docs/
// states is checked against the code. The test parses each table of docs/
// that has a "default" column, and for every row requires an entry below:
// the numbers of the row's default cell must equal the defaults of the
// Params in the code (in order, relative 1e-9; "pi", "π/4", "35 deg" and
// "9 × 21" are understood), and a word the cell must contain (an enum's or
// a bool's name) must name the code's default. A new row without an entry,
// an entry whose row is gone, and a changed default on either side fail.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "pathctl/pathctl.hpp"
#include "pathctl/plan/grid_planner.hpp"
#include "pathctl/sim/sim.hpp"

using namespace pathctl;

namespace {

using M = SkidSteer<double>;
using Car = Bicycle<double>;
using Uni = Unicycle<double>;

/// One documented default: the row `param` (the table's first cell, or its
/// "parameter" cell) of the table under the heading that starts with
/// `section` in docs/`doc`.
struct Entry {
  const char* doc;
  const char* section;
  const char* param;
  std::vector<double> numbers;  ///< the code's defaults, in the cell's order
  const char* word;             ///< a word the cell must contain ("" for none)
  bool word_is_code_default;    ///< the code's default is what `word` names
};

std::vector<Entry> entries() {
  const Hbz<M>::Params hbz{};
  const Stanley<Car>::Params st{};
  const InputScaling<Car>::Params is{};
  const AckermannPid<Car>::Params ap{};
  const OrthExp<Uni>::Params oe{};
  const Dwa<Uni>::Params dwa{};
  const HeuristicSpeed<double> hs{};
  const LocalPlanner<M>::Params lp{};
  const KinematicAStar<double>::Params gp{};
  const PurePursuit<Car>::Params pp{};
  const sim::PlantParams<M> plant{};
  const char* H = "## HBZ";
  const char* S = "## Stanley";
  const char* I = "## InputScaling";
  const char* A = "## AckermannPid";
  const char* O = "## OrthExp";
  const char* D = "## Dwa";
  const char* P = "## Speed policies";
  const char* L = "## LocalPlanner";
  const char* G = "## Global planning";
  const char* U = "## Parameters";
  const char* X = "## Plant";
  return {
      {"skid-steer.md", H, "`gains.gamma` γ", {hbz.gains.gamma}, "", true},
      {"skid-steer.md", H, "`gains.zeta` ζ", {hbz.gains.zeta}, "", true},
      {"skid-steer.md", H, "`gains.sigma` σ", {hbz.gains.sigma}, "", true},
      {"skid-steer.md", H, "`gains.theta_a` θ_a", {hbz.gains.theta_a}, "", true},
      {"skid-steer.md", H, "`gains.k_psi` k_ψ", {hbz.gains.k_psi}, "", true},
      {"skid-steer.md", H, "`gains.crab_compensation`", {}, "true", hbz.gains.crab_compensation},
      {"skid-steer.md", H, "`gains.delta` δ", {hbz.gains.delta}, "", true},
      {"skid-steer.md", H, "`v_max` V_m", {hbz.v_max}, "", true},
      {"skid-steer.md", H, "`epsilon` ε", {hbz.epsilon}, "", true},
      {"skid-steer.md", H, "`max_omega`", {hbz.max_omega}, "", true},
      {"skid-steer.md", H, "`speed_preview`", {hbz.speed_preview}, "", true},
      {"skid-steer.md", H, "`omega_margin`", {hbz.omega_margin}, "", true},
      {"skid-steer.md", H, "`omega_source`", {}, "implicit", hbz.omega_source == OmegaSource::implicit},
      {"skid-steer.md", H, "`reset_distance`", {hbz.reset_distance}, "", true},

      {"car-like.md", S, "`k`", {st.k}, "", true},
      {"car-like.md", S, "`k_soft`", {st.k_soft}, "", true},
      {"car-like.md", S, "`k_heading`", {st.k_heading}, "", true},
      {"car-like.md", S, "`speed_source`", {}, "`measured`", st.speed_source == SpeedSource::measured},
      {"car-like.md", S, "`cruise.*`", {}, "see pure-pursuit.md", true},
      {"car-like.md", I, "`k` (pole)", {is.k}, "", true},
      {"car-like.md", I, "`cruise.*`", {}, "see pure-pursuit.md", true},
      {"car-like.md", I, "`turn_heading`", {is.turn_heading}, "", true},
      {"car-like.md", I, "`turn_speed`", {is.turn_speed}, "", true},
      {"car-like.md", A, "`k1`, `k2`", {ap.k1, ap.k2}, "", true},
      {"car-like.md", A, "`dead_time`", {ap.dead_time}, "", true},
      {"car-like.md", A, "`waypoint_spacing`", {ap.waypoint_spacing}, "", true},
      {"car-like.md", A, "`pid`", {ap.pid.kp, ap.pid.ki, ap.pid.kd, ap.pid.tau_d}, "", true},

      {"generic.md", P, "`k_curvature`, `lookahead`, `sample_spacing`", {hs.k_curvature, hs.lookahead, hs.sample_spacing}, "", true},
      {"generic.md", P, "`k_omega`", {hs.k_omega}, "", true},
      {"generic.md", P, "`k_obstacle`, `obstacle_range`", {hs.k_obstacle, hs.obstacle_range}, "", true},
      {"generic.md", P, "`k_goal`, `goal_cap`", {hs.k_goal, hs.goal_cap}, "", true},
      {"generic.md", O, "`k`", {oe.k}, "", true},
      {"generic.md", O, "`cruise.speed` v_n", {oe.cruise.speed}, "", true},
      {"generic.md", O, "`kp`, `kd` (unicycle)", {oe.kp, oe.kd}, "", true},
      {"generic.md", O, "`steer_pid`", {oe.steer_pid.kp}, "", true},
      {"generic.md", O, "`k1`, `k2` (omni heading)", {oe.k1, oe.k2}, "", true},
      {"generic.md", O, "`heading_mode`, `heading`, `look_at`", {}, "along_path",
       oe.heading_mode == HeadingMode::along_path},
      {"generic.md", D, "`v_max`, `omega_max`", {dwa.v_max, dwa.omega_max}, "", true},
      {"generic.md", D, "`accel_v`, `accel_w`, `window_time`", {dwa.accel_v, dwa.accel_w, dwa.window_time}, "", true},
      {"generic.md", D, "`brake_v`, `brake_w`", {dwa.brake_v, dwa.brake_w}, "", true},
      {"generic.md", D, "`samples_v` × `samples_w`", {double(dwa.samples_v), double(dwa.samples_w)}, "", true},
      {"generic.md", D, "`horizon`, `rollout_step`", {dwa.horizon, dwa.rollout_step}, "", true},
      {"generic.md", D, "`heading_time`", {dwa.heading_time}, "", true},
      {"generic.md", D, "`alpha`, `beta`, `gamma`", {dwa.alpha, dwa.beta, dwa.gamma}, "", true},
      {"generic.md", D, "`dist_max`, `aim_distance`", {dwa.dist_max, dwa.aim_distance}, "", true},
      {"generic.md", D, "`footprint` + `safety_margin`",
       {dwa.footprint.length, dwa.footprint.width, dwa.safety_margin}, "", true},

      {"planning.md", L, "`update_interval`", {lp.update_interval}, "", true},
      {"planning.md", L, "`min_step`, `max_step`", {lp.min_step, lp.max_step}, "", true},
      {"planning.md", L, "`max_steer`", {lp.max_steer}, "", true},
      {"planning.md", L, "`wheelbase`", {lp.wheelbase}, "", true},
      {"planning.md", L, "`depth`, `max_nodes`", {double(lp.depth), double(lp.max_nodes)}, "", true},
      {"planning.md", L, "`order`", {}, "`beam`", lp.order == SearchOrder::beam},
      {"planning.md", L, "`corridor`", {lp.corridor}, "", true},
      {"planning.md", L, "`footprint`", {lp.footprint.length, lp.footprint.width}, "", true},
      {"planning.md", L, "`safety`", {lp.safety}, "", true},
      {"planning.md", L, "`front_margin_per_speed`", {lp.front_margin_per_speed}, "", true},
      {"planning.md", L, "`weights`",
       {lp.weights.distance, lp.weights.distance_change, lp.weights.curvature, lp.weights.curvature_change,
        lp.weights.obstacle, lp.weights.k_obstacle},
       "", true},
      {"planning.md", L, "`restructure`", {}, "true", lp.restructure},
      {"planning.md", L, "`full_length_arcs`", {}, "true", lp.full_length_arcs},
      {"planning.md", L, "`stop_at_first_leaf`", {}, "false", !lp.stop_at_first_leaf},
      {"planning.md", L, "`frame`", {}, "world", lp.frame == PathFrame::world},
      {"planning.md", L, "`sample_spacing`", {lp.sample_spacing}, "", true},
      {"planning.md", G, "`step`", {gp.step}, "", true},
      {"planning.md", G, "`min_turn_radius`", {gp.min_turn_radius}, "", true},
      {"planning.md", G, "`curvatures_per_side`", {double(gp.curvatures_per_side)}, "", true},
      {"planning.md", G, "`heading_bins`, `state_cell`", {double(gp.heading_bins), gp.state_cell}, "", true},
      {"planning.md", G, "`robot_radius`", {gp.robot_radius}, "", true},
      {"planning.md", G, "`goal_tolerance`, `goal_heading_tolerance`", {gp.goal_tolerance, gp.goal_heading_tolerance},
       "", true},
      {"planning.md", G, "`max_expansions`", {double(gp.max_expansions)}, "", true},

      {"pure-pursuit.md", U, "`cruise.speed`", {pp.cruise.speed}, "", true},
      {"pure-pursuit.md", U, "`cruise.max_lateral_accel`", {pp.cruise.max_lateral_accel}, "", true},
      {"pure-pursuit.md", U, "`cruise.goal.max_decel`", {pp.cruise.goal.max_decel}, "", true},
      {"pure-pursuit.md", U, "`cruise.goal.min_speed`", {pp.cruise.goal.min_speed}, "", true},
      {"pure-pursuit.md", U, "`cruise.goal.tolerance`", {pp.cruise.goal.tolerance}, "", true},
      {"pure-pursuit.md", U, "`cruise.goal.lateral_tolerance`", {pp.cruise.goal.lateral_tolerance}, "", true},
      {"pure-pursuit.md", U, "`cruise.goal.heading_tolerance`", {pp.cruise.goal.heading_tolerance}, "", true},
      {"pure-pursuit.md", U, "`cruise.tight_turn.mode`", {}, "cut", pp.cruise.tight_turn.mode == TightTurnMode::cut},
      {"pure-pursuit.md", U, "`cruise.tight_turn.speed`", {pp.cruise.tight_turn.speed}, "", true},
      {"pure-pursuit.md", U, "`cruise.tight_turn.max_deviation`", {pp.cruise.tight_turn.max_deviation}, "", true},
      {"pure-pursuit.md", U, "`cruise.tight_turn.rejoined`", {pp.cruise.tight_turn.rejoined}, "", true},
      {"pure-pursuit.md", U, "`lookahead_gain`", {pp.lookahead_gain}, "", true},
      {"pure-pursuit.md", U, "`lookahead_min`", {pp.lookahead_min}, "", true},
      {"pure-pursuit.md", U, "`lookahead_max`", {pp.lookahead_max}, "", true},
      {"pure-pursuit.md", U, "`speed_source`", {}, "`measured`", pp.speed_source == SpeedSource::measured},
      {"pure-pursuit.md", U, "`projection`", {}, "see concepts", true},

      {"simulation.md", X, "`truth`", {}, "none", !plant.truth.valid()},
      {"simulation.md", X, "`tau[channel]`", {plant.tau[0]}, "", plant.tau[1] == plant.tau[0]},
      {"simulation.md", X, "`delay_periods`", {double(plant.delay_periods)}, "", true},
      {"simulation.md", X, "`substeps`", {double(plant.substeps)}, "", true},
      {"simulation.md", X, "`pose_sigma_xy`, `pose_sigma_theta`", {plant.pose_sigma_xy, plant.pose_sigma_theta}, "",
       true},
      {"simulation.md", X, "`twist_sigma_v`, `twist_sigma_omega`", {plant.twist_sigma_v, plant.twist_sigma_omega}, "",
       true},
      {"simulation.md", X, "`seed`", {double(plant.seed)}, "", true},
      {"simulation.md", X, "`jumps`", {}, "none", plant.jumps.empty()},
      {"simulation.md", X, "`slip_x`, `slip_y`", {plant.slip_x, plant.slip_y}, "", true},
      {"simulation.md", X, "`changes`", {}, "none", plant.changes.empty()},
  };
}

/// A row of a docs table with a "default" column.
struct Row {
  std::string section, param, value;
};

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool escaped = false;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '\\' && !escaped) {
      escaped = true;
      cur += c;
      continue;
    }
    if (c == '|' && !escaped) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
    escaped = false;
  }
  for (auto& s : out) {
    const auto a = s.find_first_not_of(' ');
    const auto b = s.find_last_not_of(' ');
    s = a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  }
  return out;
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// Every row of every table with a "default" column in docs/`doc`.
std::vector<Row> default_rows(const std::string& doc) {
  std::ifstream in(std::string(PATHCTL_SOURCE_DIR) + "/docs/" + doc);
  REQUIRE(in.good());
  std::vector<Row> rows;
  std::string line, section;
  bool in_table = false;
  int param_col = -1, default_col = -1;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) section = line;
    if (line.rfind("|", 0) != 0) {
      in_table = false;
      continue;
    }
    const auto cells = cells_of(line);
    if (!in_table) {
      in_table = true;
      param_col = default_col = -1;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const auto c = lower(cells[i]);
        if (c == "default") default_col = static_cast<int>(i);
        if (c == "parameter" && param_col < 0) param_col = static_cast<int>(i);
      }
      if (param_col < 0) param_col = 0;
      continue;
    }
    if (default_col < 0 || line.find_first_not_of("|-: ") == std::string::npos) continue;
    if (static_cast<int>(cells.size()) <= default_col) continue;
    rows.push_back({section, cells[static_cast<std::size_t>(param_col)], cells[static_cast<std::size_t>(default_col)]});
  }
  return rows;
}

/// The numbers a default cell states, in order: decimal numbers (not parts
/// of words such as "d2p" or of units such as "1/s"), "pi"/"π" with an
/// optional "/n", and "N deg" converted to radians.
std::vector<double> numbers_in(const std::string& cell) {
  const double pi = 3.14159265358979323846;
  std::vector<double> out;
  const std::regex tok(R"((π|pi)(/(\d+))?|(\d+(\.\d+)?(e[-+]?\d+)?)( deg)?)");
  for (auto it = std::sregex_iterator(cell.begin(), cell.end(), tok); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    const auto at = static_cast<std::size_t>(m.position(0));
    const auto end = at + static_cast<std::size_t>(m.length(0));
    const bool word_before = at > 0 && (std::isalnum(static_cast<unsigned char>(cell[at - 1])) ||
                                        cell[at - 1] == '_' || cell[at - 1] == '/' || cell[at - 1] == '-');
    const bool unit_after = end < cell.size() && (cell[end] == '/' || std::isalpha(static_cast<unsigned char>(cell[end])));
    if (m[1].matched) {
      const auto after = static_cast<std::size_t>(m.position(1) + m.length(1));
      if (word_before || (!m[2].matched && after < cell.size() && std::isalpha(static_cast<unsigned char>(cell[after])))) continue;
      out.push_back(m[3].matched ? pi / std::stod(m[3].str()) : pi);
      continue;
    }
    if (word_before || unit_after) continue;
    const double v = std::stod(m[4].str());
    out.push_back(m[7].matched ? v * pi / 180.0 : v);
  }
  return out;
}

}  // namespace

TEST_CASE("numbers_in reads the forms the docs tables use", "[docs]") {
  CHECK(numbers_in("2, 0.5") == std::vector<double>{2, 0.5});
  CHECK(numbers_in("kp 1, ki 1 1/s, kd 0.05 s, τ_d 0.05 s") == std::vector<double>{1, 1, 0.05, 0.05});
  CHECK(numbers_in("9 × 21").size() == 2);
  CHECK(numbers_in("d2p 3.5, delta-d2p 1.5, kappa 4.0") == std::vector<double>{3.5, 1.5, 4.0});
  CHECK(numbers_in("35 deg (original)")[0] == Approx(35 * 3.14159265358979323846 / 180));
  CHECK(numbers_in("π/4")[0] == Approx(3.14159265358979323846 / 4));
  CHECK(numbers_in("0.3, pi (any)")[1] == Approx(3.14159265358979323846));
  CHECK(numbers_in("`measured`").empty());
}

TEST_CASE("Every default a docs table states is the code's default", "[docs][issue14]") {
  const auto all = entries();
  std::set<std::string> docs;
  for (const auto& e : all) docs.insert(e.doc);
  std::set<std::string> used;
  for (const auto& doc : docs) {
    for (const auto& row : default_rows(doc)) {
      const Entry* found = nullptr;
      for (const auto& e : all) {
        if (doc == e.doc && row.section.rfind(e.section, 0) == 0 && row.param == e.param) found = &e;
      }
      INFO("docs/" << doc << " [" << row.section << "] row '" << row.param << "' default '" << row.value << "'");
      REQUIRE(found != nullptr);  // a documented default the test does not know: add an entry
      used.insert(doc + "|" + found->section + "|" + found->param);
      const auto got = numbers_in(row.value);
      REQUIRE(got.size() == found->numbers.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        INFO("number " << i << ": docs " << got[i] << ", code " << found->numbers[i]);
        CHECK(std::abs(got[i] - found->numbers[i]) <= 1e-9 * std::max(1.0, std::abs(got[i])));
      }
      if (found->word[0]) CHECK(row.value.find(found->word) != std::string::npos);
      CHECK(found->word_is_code_default);
    }
  }
  for (const auto& e : all) {
    INFO("entry without a docs row: docs/" << e.doc << " [" << e.section << "] " << e.param);
    CHECK(used.count(std::string(e.doc) + "|" + e.section + "|" + e.param) == 1);
  }
}
