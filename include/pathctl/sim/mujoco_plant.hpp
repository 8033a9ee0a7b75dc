// SPDX-License-Identifier: MIT
// pathctl::sim - MujocoPlant: a physics plant. The controllers meet contact
// dynamics that no law's model was written from: MuJoCo (Debian
// libmujoco-dev 2.2.2) integrates a rigid vehicle on wheels with friction,
// rolling resistance and soft contact, so skid-steer slip, its ICRs and
// their dependence on speed and turn rate come out of the contact forces.
//
// Optional component: this header needs <mujoco/mujoco.h> and the library
// (CMake target pathctl::mujoco, `find_package(pathctl COMPONENTS mujoco)`);
// the rest of pathctl stays Eigen-only.
//
// The same interface as sim::Plant (S, Command, create, step, observe,
// true_state, true_twist, measured, applied, time, dt), so sim::run, the
// metrics and the comparisons drive either plant.
//
// Per control period dt (a whole number of physics steps of
// MujocoParams::timestep; 500 Hz by default):
//   1.-3. the drive of sim::Plant (plant_detail::DriveChain): the command delay of
//         PlantParams::delay_periods, saturation at the true model's
//         channel limits, lag and rate limit per physics step; the command
//         is held between control periods;
//   4.    the applied channels become wheel servo set-points: velocity
//         servos whose torque limit (the MJCF's forcerange) is what lets the
//         wheels slip under load; for the car, position-servo steering with
//         the Ackermann angle of each front wheel and an electronic
//         differential on the driven rear wheels;
//   5.    mj_step with the implicit integrator (2.2.2 has no implicitfast);
//   6.    sensors: the pose and body twist of the vehicle frame, the wheel
//         joints' speeds times the wheel radius, through plant_detail::Sensors
//         (pose jumps and seeded noise exactly as sim::Plant).
//
// Vehicle files (share/mujoco/*.xml, installed to share/pathctl/mujoco) are
// MJCF without includes or meshes, with: a body "base" with a free joint,
// whose frame is the model's reference point (the vehicle centre for
// skid-steer and differential drive, the rear-axle centre for the car);
// velocity actuators named "left*" / "right*" (skid-steer, differential
// drive) or "drive_left" / "drive_right" and position actuators
// "steer_left" / "steer_right" (car); numerics "wheel_radius" [m], and for
// the car "wheelbase" and "track" [m]. The ground is written by the plant
// (Ground): a plane, terrain strips, a slope and a bumpy height field. The
// wheels' contacts take the terrain under each wheel's centre (the wheel
// geoms get contact priority over the ground and the terrain's friction
// and softness, updated every control period), so a strip edge is crossed
// wheel by wheel.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "pathctl/core/contract.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/model/bicycle.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/model/unicycle.hpp"
#include "pathctl/sim/plant.hpp"
#include "pathctl/sim/scenarios.hpp"

#ifndef PATHCTL_MUJOCO_VEHICLE_DIR
#define PATHCTL_MUJOCO_VEHICLE_DIR ""
#endif

namespace pathctl {
namespace sim {

/// A ground surface: the contact parameters of the wheels on it and their
/// rolling resistance.
///
/// Contacts are MuJoCo's condim 3 (sliding friction, isotropic Coulomb): a
/// cylinder wheel touches the ground along its rim edges, so its spin about
/// the ground normal already scrubs. Torsional and rolling friction
/// (condim 6) are not used: with 2.2.2's pyramidal cones they held the
/// car's free front wheels from rolling and braked the casters (seen while
/// building the vehicles). Rolling resistance is instead a Coulomb torque on
/// each wheel joint, Crr x the wheel's static load x its radius.
struct Terrain {
  const char* name{"grass"};        ///< name for tables
  double friction{0.55};            ///< sliding friction coefficient [-]
  double rolling_resistance{0.06};  ///< Crr: rolling resistance force per normal force [-]
  double timeconst{0.04};           ///< contact softness: solref time constant [s] (>= 2 physics steps)
  double dampratio{1.0};            ///< contact damping ratio [-]

  /// Grass: rubber on dry turf slides at mu 0.5-0.6; rolling resistance
  /// Crr 0.05-0.1 for small robot wheels (0.06); soft (the wheel sinks a
  /// few mm: time constant 40 ms).
  static Terrain grass() { return {"grass", 0.55, 0.06, 0.04, 1.0}; }
  /// Gravel / macadam: mu about 0.6, Crr about 0.04, firmer than grass.
  static Terrain gravel() { return {"gravel", 0.6, 0.04, 0.03, 1.0}; }
  /// Vinyl / indoor floor: rubber on a smooth floor, mu about 0.8, Crr
  /// 0.01, hard.
  static Terrain vinyl() { return {"vinyl", 0.8, 0.01, 0.01, 1.0}; }
  /// Ice: mu about 0.1, Crr 0.01, hard.
  static Terrain ice() { return {"ice", 0.1, 0.01, 0.01, 1.0}; }

  /// Field-by-field check: friction > 0, rolling resistance >= 0, time
  /// constant and damping ratio > 0 (all finite).
  Validation validate() const noexcept {
    pathctl::detail::Validator v("Terrain");
    v.positive("friction", friction)
        .nonnegative("rolling_resistance", rolling_resistance)
        .positive("timeconst", timeconst)
        .positive("dampratio", dampratio);
    return v.result();
  }
};

/// From `x` [m] (world frame) on, in +x, the ground is `terrain`.
struct TerrainStrip {
  double x{0};        ///< start of the strip along world x [m]
  Terrain terrain{};  ///< its surface
};

/// A bumpy patch: a height field of smooth bumps over a rectangle.
struct Bumps {
  double height{0};       ///< peak height above the ground [m] (0: no bumps)
  double wavelength{1.0};  ///< typical bump spacing [m]
  double x_min{-5};        ///< extent along world x: from [m]
  double x_max{5};         ///< extent along world x: to [m]
  double y_min{-5};        ///< extent along world y: from [m]
  double y_max{5};         ///< extent along world y: to [m]
  double resolution{0.05};  ///< grid spacing of the height field [m]
  std::uint64_t seed{1};    ///< bump phases' seed
};

/// The ground the plant writes around the vehicle.
struct Ground {
  Terrain terrain{Terrain::grass()};  ///< surface everywhere (before the first strip)
  std::vector<TerrainStrip> strips;   ///< terrain changes along +x, in increasing x
  double slope{0};                    ///< uniform slope [rad], uphill along world +x (gravity tilted; |slope| < 0.8)
  Bumps bumps{};                      ///< a bumpy patch (height 0: none)
  double half_extent{500};            ///< half size of the ground [m]

  /// Field-by-field check (terrains, strips in increasing x, slope, bumps).
  Validation validate() const noexcept {
    pathctl::detail::Validator v("Ground");
    v.sub("terrain", terrain.validate());
    for (std::size_t i = 0; i < strips.size(); ++i) {
      v.finite("strips.x", strips[i].x)
          .that(i == 0 || strips[i].x > strips[i - 1].x, "strips.x", strips[i].x, "> the previous strip's x")
          .that(std::abs(strips[i].x) < half_extent, "strips.x", strips[i].x, "inside the ground (|x| < half_extent)")
          .sub("strips.terrain", strips[i].terrain.validate());
    }
    v.in("slope", slope, -0.8, 0.8, "in [-0.8, 0.8] rad")
        .nonnegative("bumps.height", bumps.height)
        .positive("half_extent", half_extent);
    if (bumps.height > 0) {
      v.positive("bumps.wavelength", bumps.wavelength)
          .positive("bumps.resolution", bumps.resolution)
          .that(bumps.x_max > bumps.x_min, "bumps.x_max", bumps.x_max, "> bumps.x_min")
          .that(bumps.y_max > bumps.y_min, "bumps.y_max", bumps.y_max, "> bumps.y_min")
          .that((bumps.x_max - bumps.x_min) / bumps.resolution < 4000 &&
                    (bumps.y_max - bumps.y_min) / bumps.resolution < 4000,
                "bumps.resolution", bumps.resolution, "at most 4000 grid cells per side");
    }
    return v.result();
  }
};

/// Everything a physics plant is built from.
template <class Model>
struct MujocoParams {
  /// The drive and sensors: `truth` gives the channel limits and, for the
  /// differential drive, the track of the wheel mapping (its kinematic
  /// parameters are otherwise unused: the physics is the truth); tau,
  /// delay_periods, the noise, seed and pose jumps as in sim::Plant.
  /// substeps is unused (the physics step is `timestep`); slip and changes
  /// are kinematic-plant features and must be left empty (Ground::strips
  /// change the terrain here).
  PlantParams<Model> drive{};
  std::string vehicle;     ///< MJCF vehicle file (see vehicle_file())
  Ground ground{};         ///< the ground
  double timestep{0.002};  ///< physics step [s]; the control period is a whole number of them
  double payload{0};       ///< extra mass on the base [kg], inertia scaled with it
  double settle_time{0.3};  ///< physics time before t = 0 with the wheels held, to settle the contacts [s]
  /// The drive holds (brakes) its wheels while the applied speed is below
  /// 1e-3 m/s (every channel; the car: its speed), with the servo's torque
  /// limit as a Coulomb friction on each driven joint: velocity servos alone
  /// creep downhill under load (kv x creep speed = holding torque).
  bool hold_at_rest{true};

  /// Field-by-field check.
  Validation validate() const noexcept {
    pathctl::detail::Validator v("MujocoParams");
    v.sub("drive", drive.validate())
        .that(drive.slip_x == 0 && drive.slip_y == 0, "drive.slip_x", drive.slip_x + drive.slip_y,
              "0 (slip comes from the contacts)")
        .that(drive.changes.empty(), "drive.changes", drive.changes.size(), "empty (use ground.strips)")
        .that(!vehicle.empty(), "vehicle", 0, "a vehicle file")
        .sub("ground", ground.validate())
        .in("timestep", timestep, 1e-4, 0.01, "in [1e-4, 0.01] s")
        .nonnegative("payload", payload)
        .nonnegative("settle_time", settle_time);
    return v.result();
  }
};

/// The path of a vehicle file shipped with pathctl: "summit_xl", "rmp440",
/// "diff_drive" or "car" (the directory is set by the pathctl::mujoco target;
/// a name with a '/' or ending in ".xml" is returned unchanged).
inline std::string vehicle_file(const std::string& name) {
  if (name.find('/') != std::string::npos || (name.size() > 4 && name.compare(name.size() - 4, 4, ".xml") == 0)) {
    return name;
  }
  return std::string(PATHCTL_MUJOCO_VEHICLE_DIR) + "/" + name + ".xml";
}

namespace mujoco_detail {

/// Frees MuJoCo's model.
struct MjModelFree {
  /// Free `m`.
  void operator()(mjModel* m) const noexcept { mj_deleteModel(m); }
};
/// Frees MuJoCo's data.
struct MjDataFree {
  /// Free `d`.
  void operator()(mjData* d) const noexcept { mj_deleteData(d); }
};

/// A number in MJCF text (full precision).
inline std::string mj_num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

/// The ground attributes of a terrain.
inline std::string terrain_attrs(const Terrain& t) {
  return " priority=\"1\" condim=\"3\" friction=\"" + mj_num(t.friction) + " 0 0\" solref=\"" +
         mj_num(t.timeconst) + " " + mj_num(t.dampratio) + "\"";
}

/// The MJCF world: the vehicle file's text with the ground's sections
/// appended before its closing tag (MJCF merges repeated sections).
inline std::string world_xml(const std::string& vehicle_text, std::size_t close, const Ground& g, double timestep) {
  std::string w;
  const double gz = 9.81;
  w += "<option timestep=\"" + mj_num(timestep) + "\" integrator=\"implicit\" gravity=\"" +
       mj_num(-gz * std::sin(g.slope)) + " 0 " + mj_num(-gz * std::cos(g.slope)) + "\"/>\n";
  const bool bumps = g.bumps.height > 0;
  int nrow = 0, ncol = 0;
  if (bumps) {
    ncol = static_cast<int>(std::ceil((g.bumps.x_max - g.bumps.x_min) / g.bumps.resolution)) + 1;
    nrow = static_cast<int>(std::ceil((g.bumps.y_max - g.bumps.y_min) / g.bumps.resolution)) + 1;
    w += "<asset><hfield name=\"pathctl_bumps\" nrow=\"" + std::to_string(nrow) + "\" ncol=\"" + std::to_string(ncol) +
         "\" size=\"" + mj_num(0.5 * (g.bumps.x_max - g.bumps.x_min)) + " " +
         mj_num(0.5 * (g.bumps.y_max - g.bumps.y_min)) + " " + mj_num(g.bumps.height) + " 0.05\"/></asset>\n";
  }
  w += "<worldbody>\n";
  // The ground plane (cylinder-plane contacts are MuJoCo's stable special
  // case; boxes as ground tiles gave single bouncing contacts). Terrain
  // strips act through the wheels' own contact parameters (MujocoPlant).
  w += "<geom name=\"ground\" type=\"plane\" size=\"" + mj_num(g.half_extent) + " " + mj_num(g.half_extent) +
       " 0.1\"" + terrain_attrs(g.terrain) + " rgba=\"0.4 0.55 0.3 1\"/>\n";
  if (bumps) {
    // The patch's base at z = 0: the bumps rise above the plane.
    w += "<geom name=\"bumps\" type=\"hfield\" hfield=\"pathctl_bumps\" pos=\"" +
         mj_num(0.5 * (g.bumps.x_min + g.bumps.x_max)) + " " + mj_num(0.5 * (g.bumps.y_min + g.bumps.y_max)) +
         " 0\"" + terrain_attrs(g.terrain) + "/>\n";
  }
  w += "</worldbody>\n";
  std::string out = vehicle_text.substr(0, close);
  out += w;
  out += vehicle_text.substr(close);
  return out;
}

/// Smooth bumps in [0, 1], zero at the patch border (a raised-cosine
/// window), into MuJoCo's height field (row-major, row = y).
inline void fill_bumps(mjModel* m, int id, const Bumps& b) {
  const int nrow = m->hfield_nrow[id], ncol = m->hfield_ncol[id];
  float* data = m->hfield_data + m->hfield_adr[id];
  std::mt19937_64 rng(b.seed);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * 3.14159265358979323846);
  std::uniform_real_distribution<double> scale(0.7, 1.4);
  std::array<double, 12> p{};
  for (double& v : p) v = phase(rng);
  std::array<double, 3> k{};
  for (double& v : k) v = 2.0 * 3.14159265358979323846 / (b.wavelength * scale(rng));
  double hmax = 0;
  std::vector<double> h(static_cast<std::size_t>(nrow) * static_cast<std::size_t>(ncol));
  for (int r = 0; r < nrow; ++r) {
    for (int c = 0; c < ncol; ++c) {
      const double x = b.x_min + (b.x_max - b.x_min) * c / std::max(1, ncol - 1);
      const double y = b.y_min + (b.y_max - b.y_min) * r / std::max(1, nrow - 1);
      double z = 0;
      for (std::size_t i = 0; i < 3; ++i) {
        z += (1 + std::sin(k[i] * x + p[4 * i]) * std::sin(k[i] * y + p[4 * i + 1])) *
             (1 + 0.5 * std::sin(0.5 * k[i] * (x + y) + p[4 * i + 2]));
      }
      const double u = std::min({x - b.x_min, b.x_max - x, y - b.y_min, b.y_max - y}) / b.wavelength;
      const double win = u >= 1 ? 1.0 : 0.5 - 0.5 * std::cos(3.14159265358979323846 * std::max(0.0, u));
      z *= win;
      h[static_cast<std::size_t>(r) * static_cast<std::size_t>(ncol) + static_cast<std::size_t>(c)] = z;
      hmax = std::max(hmax, z);
    }
  }
  for (std::size_t i = 0; i < h.size(); ++i) data[i] = static_cast<float>(hmax > 0 ? h[i] / hmax : 0.0);
}

}  // namespace mujoco_detail

/// A vehicle in MuJoCo with the drive and sensors of sim::Plant. Model is
/// SkidSteer, Unicycle (differential drive) or Bicycle (car); omni and
/// double-steering robots stay on the kinematic sim::Plant.
template <class Model>
class MujocoPlant {
  static_assert(std::is_same<Model, SkidSteer<typename Model::Scalar>>::value ||
                    std::is_same<Model, Unicycle<typename Model::Scalar>>::value ||
                    std::is_same<Model, Bicycle<typename Model::Scalar>>::value,
                "MujocoPlant: SkidSteer, Unicycle or Bicycle (omni and double steering stay kinematic)");

 public:
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  /// The model's state.
  using State = typename Model::State;
  /// The model's native command.
  using Command = typename Model::Command;
  /// Number of command channels.
  static constexpr int N = Command::channels;
  /// True for the car (Bicycle).
  static constexpr bool car = std::is_same<Model, Bicycle<S>>::value;

  /// Load the vehicle, write the ground, place the vehicle at `initial`
  /// (x, y, heading; the car's steering) and settle it. Fails with a message
  /// naming the file and what is wrong: unreadable file, MJCF error, missing
  /// base body, actuators or numerics, a control period `dt` [s] that is not
  /// a whole number of physics steps.
  static Result<MujocoPlant> create(MujocoParams<Model> params, State initial, S dt) {
    if (const Validation v = params.validate(); !v.ok()) return to_error(v);
    if (!(is_finite(dt) && dt > S(0))) {
      return make_error(Status::invalid_params, "MujocoPlant: control period dt must be finite and > 0");
    }
    if (!initial.pose.is_finite()) return make_error(Status::invalid_params, "MujocoPlant: initial pose must be finite");
    const double ratio = double(dt) / params.timestep;
    const long sub = std::lround(ratio);
    if (sub < 1 || std::abs(ratio - double(sub)) > 1e-6 * ratio) {
      return make_error(Status::invalid_params, "MujocoPlant: the control period dt = " + mujoco_detail::mj_num(double(dt)) +
                                                    " s is not a whole number of physics steps (timestep " +
                                                    mujoco_detail::mj_num(params.timestep) + " s)");
    }
    const std::string file = params.vehicle;
    std::ifstream in(file, std::ios::binary);
    if (!in) return make_error(Status::invalid_params, "MujocoPlant: cannot read vehicle file '" + file + "'");
    std::stringstream buf;
    buf << in.rdbuf();
    const std::string text = buf.str();
    const std::size_t close = text.rfind("</mujoco>");
    if (close == std::string::npos) {
      return make_error(Status::invalid_params, "MujocoPlant: " + file + ": no </mujoco> (not an MJCF file)");
    }
    const std::string xml = mujoco_detail::world_xml(text, close, params.ground, params.timestep);

    MujocoPlant p;
    {
      auto vfs = std::make_unique<mjVFS>();
      mj_defaultVFS(vfs.get());
      const char* name = "pathctl_world.xml";
      if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
        return make_error(Status::invalid_params, "MujocoPlant: " + file + ": cannot make the MuJoCo file");
      }
      std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
      char err[1024] = "";
      p.m_.reset(mj_loadXML(name, vfs.get(), err, sizeof err));
      mj_deleteVFS(vfs.get());
      if (!p.m_) return make_error(Status::invalid_params, "MujocoPlant: " + file + ": MJCF error: " + err);
    }
    mjModel* m = p.m_.get();
    auto fail = [&](const std::string& what) { return make_error(Status::invalid_params, "MujocoPlant: " + file + ": " + what); };
    p.base_ = mj_name2id(m, mjOBJ_BODY, "base");
    if (p.base_ < 0) return fail("no body named \"base\"");
    const int j = m->body_jntadr[p.base_];
    if (m->body_jntnum[p.base_] < 1 || m->jnt_type[j] != mjJNT_FREE) return fail("the body \"base\" has no free joint");
    p.qpos0_ = m->jnt_qposadr[j];
    p.qvel0_ = m->jnt_dofadr[j];
    auto numeric = [&](const char* n, double& out) {
      const int id = mj_name2id(m, mjOBJ_NUMERIC, n);
      if (id < 0 || m->numeric_size[id] < 1) return false;
      out = m->numeric_data[m->numeric_adr[id]];
      return std::isfinite(out) && out > 0;
    };
    if (!numeric("wheel_radius", p.radius_)) return fail("no positive numeric \"wheel_radius\"");
    if constexpr (car) {
      if (!numeric("wheelbase", p.wheelbase_)) return fail("no positive numeric \"wheelbase\"");
      if (!numeric("track", p.track_)) return fail("no positive numeric \"track\"");
    }
    for (int a = 0; a < m->nu; ++a) {
      const char* an = mj_id2name(m, mjOBJ_ACTUATOR, a);
      const std::string n = an ? an : "";
      const bool joint = m->actuator_trntype[a] == mjTRN_JOINT;
      const int jid = m->actuator_trnid[2 * a];
      Servo s{a, joint ? m->jnt_dofadr[jid] : -1, joint ? m->jnt_qposadr[jid] : -1};
      if (!joint) continue;
      if (!car && n.rfind("left", 0) == 0) p.left_.push_back(s);
      if (!car && n.rfind("right", 0) == 0) p.right_.push_back(s);
      if (car && n == "drive_left") p.left_.push_back(s);
      if (car && n == "drive_right") p.right_.push_back(s);
      if (car && n == "steer_left") p.steer_l_ = s;
      if (car && n == "steer_right") p.steer_r_ = s;
    }
    if (p.left_.empty() || p.right_.empty()) {
      return fail(car ? "no joint actuators \"drive_left\" and \"drive_right\""
                      : "no joint actuators named \"left*\" and \"right*\"");
    }
    if (car && (p.steer_l_.actuator < 0 || p.steer_r_.actuator < 0)) {
      return fail("no joint actuators \"steer_left\" and \"steer_right\"");
    }
    if (params.payload > 0) {
      const double k = (m->body_mass[p.base_] + params.payload) / m->body_mass[p.base_];
      m->body_mass[p.base_] *= k;
      for (int i = 0; i < 3; ++i) m->body_inertia[3 * p.base_ + i] *= k;
    }
    if (params.ground.bumps.height > 0) mujoco_detail::fill_bumps(m, mj_name2id(m, mjOBJ_HFIELD, "pathctl_bumps"), params.ground.bumps);
    p.d_.reset(mj_makeData(m));
    if (!p.d_) return fail("MuJoCo could not allocate its data");
    mjData* d = p.d_.get();
    if (params.payload > 0) mj_setConst(m, d);

    p.params_ = std::move(params);
    p.dt_ = dt;
    p.substeps_ = static_cast<int>(sub);
    p.x_ = initial;
    // Place the vehicle: the model's height, the initial heading.
    d->qpos[p.qpos0_ + 0] = double(initial.pose.x);
    d->qpos[p.qpos0_ + 1] = double(initial.pose.y);
    d->qpos[p.qpos0_ + 2] = m->qpos0[p.qpos0_ + 2] + 0.002;
    const double th = double(initial.pose.theta);
    d->qpos[p.qpos0_ + 3] = std::cos(0.5 * th);
    d->qpos[p.qpos0_ + 4] = 0;
    d->qpos[p.qpos0_ + 5] = 0;
    d->qpos[p.qpos0_ + 6] = std::sin(0.5 * th);
    p.sensors_.seed(p.params_.drive.seed);
    p.drive_.reset(p.params_.drive, initial);
    if constexpr (car) {
      p.set_steering(double(initial.steer));
      d->qpos[p.steer_l_.qpos] = d->ctrl[p.steer_l_.actuator];
      d->qpos[p.steer_r_.qpos] = d->ctrl[p.steer_r_.actuator];
    }
    p.set_wheels(0, 0);
    mj_forward(m, d);
    // The wheels' (and casters') contacts: every colliding geom of a body
    // other than the base; they take the terrain under them (priority 2).
    for (int g = 0; g < m->ngeom; ++g) {
      const int b = m->geom_bodyid[g];
      if (b != 0 && b != p.base_ && (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0)) {
        Wheel w;
        w.geom = g;
        const int jn = m->body_jntadr[b];
        if (m->body_jntnum[b] == 1 && m->jnt_type[jn] == mjJNT_HINGE) w.dof = m->jnt_dofadr[jn];
        p.wheel_geoms_.push_back(w);
        m->geom_priority[g] = 2;
        m->geom_condim[g] = 3;
      }
    }
    if (p.wheel_geoms_.empty()) return fail("no wheel geoms (colliding geoms of bodies below \"base\")");
    double mass = 0;
    for (int b = 1; b < m->nbody; ++b) mass += m->body_mass[b];
    const double weight = mass * 9.81 * std::cos(p.params_.ground.slope);
    for (Wheel& w : p.wheel_geoms_) {
      w.load = weight / double(p.wheel_geoms_.size());
      for (const auto* side : {&p.left_, &p.right_}) {
        for (const Servo& sv : *side) {
          if (sv.dof == w.dof && w.dof >= 0 && m->actuator_forcelimited[sv.actuator]) {
            w.brake = m->actuator_forcerange[2 * sv.actuator + 1];
          }
        }
      }
    }
    p.update_terrain();
    p.set_brakes(p.params_.hold_at_rest && at_rest(p.drive_.applied()));
    const long settle = std::lround(p.params_.settle_time / p.params_.timestep);
    for (long k = 0; k < settle; ++k) mj_step(m, d);
    p.bad_ = d->warning[mjWARN_BADQACC].number;
    p.read_state();
    p.measure();
    return p;
  }

  MujocoPlant() = default;

  /// Advance one control period with `cmd` (the controller's output).
  void step(const Command& cmd) {
    const std::array<S, N> target = drive_.target(params_.drive, cmd);
    const S h = static_cast<S>(params_.timestep);
    mjModel* m = m_.get();
    mjData* d = d_.get();
    if (error_.empty()) {
      if (!params_.ground.strips.empty()) update_terrain();
      for (int k = 0; k < substeps_; ++k) {
        drive_.substep(params_.drive, target, h);
        apply(drive_.applied());
        set_brakes(params_.hold_at_rest && at_rest(drive_.applied()));
        mj_step(m, d);
      }
      if (d->warning[mjWARN_BADQACC].number != bad_) {
        error_ = "MuJoCo: unstable simulation (bad accelerations at t = " + mujoco_detail::mj_num(double(time_)) +
                 " s); the plant stops";
      } else {
        read_state();
      }
    }
    ++steps_;
    time_ = to_scalar<S>(steps_) * dt_;
    measure();
  }

  /// True state: the pose of the vehicle frame projected on the ground
  /// plane (heading of its x axis), the car's steering angle (the mean of
  /// its front wheels' angles).
  const State& true_state() const noexcept { return x_; }
  /// True body twist of the vehicle frame [m/s, m/s, rad/s].
  const Twist2<S>& true_twist() const noexcept { return twist_; }
  /// What the sensors report.
  const Measurement<S>& measured() const noexcept { return meas_; }
  /// The drive's applied channel values (after delay, lag, limits).
  Command applied() const noexcept { return Command::from_array(drive_.applied()); }
  /// Simulated time [s] (0 after the settling).
  S time() const noexcept { return time_; }
  /// Control period [s].
  S dt() const noexcept { return dt_; }
  /// The parameters.
  const MujocoParams<Model>& params() const noexcept { return params_; }
  /// Empty while the simulation is sound; otherwise why it stopped
  /// (MuJoCo reported bad accelerations; the state is then frozen).
  const std::string& error() const noexcept { return error_; }
  /// The true wheel/tread ground speeds (left, right) [m/s]: the mean wheel
  /// joint speed of each side times the wheel radius (the car: its driven
  /// rear wheels).
  WheelObservation<S> wheels() const noexcept {
    return {true, static_cast<S>(mean_speed(left_) * radius_), static_cast<S>(mean_speed(right_) * radius_)};
  }
  /// Height of the vehicle frame above z = 0 [m] (bumps, settling).
  double height() const noexcept { return d_->qpos[qpos0_ + 2]; }
  /// The MuJoCo model (read it; changing it is at the caller's risk).
  const mjModel* mj_model() const noexcept { return m_.get(); }
  /// The MuJoCo data.
  const mjData* mj_data() const noexcept { return d_.get(); }

  /// An observation for a controller from the current measurement.
  Observation<S> observe() const noexcept { return observation_of(meas_, dt_); }

  /// The terrain at world x [m]: the last strip starting at or before x,
  /// else the ground's terrain.
  const Terrain& terrain_at(double x) const noexcept {
    const Terrain* t = &params_.ground.terrain;
    for (const auto& s : params_.ground.strips) {
      if (x >= s.x) t = &s.terrain;
    }
    return *t;
  }

 private:
  /// Each wheel's contact parameters and rolling resistance from the terrain
  /// under its centre (once per control period: a wheel crosses a strip
  /// edge within one).
  void update_terrain() {
    mjModel* m = m_.get();
    for (Wheel& w : wheel_geoms_) {
      const Terrain& t = terrain_at(d_->geom_xpos[3 * w.geom]);
      m->geom_friction[3 * w.geom + 0] = t.friction;
      m->geom_friction[3 * w.geom + 1] = 0;
      m->geom_friction[3 * w.geom + 2] = 0;
      m->geom_solref[mjNREF * w.geom + 0] = t.timeconst;
      m->geom_solref[mjNREF * w.geom + 1] = t.dampratio;
      // Contact impedance 0.99 (MuJoCo's default 0.9-0.95 let a braked
      // Summit XL creep down a 0.2 rad grass slope at 1.2 cm/s; 0.99 and
      // 0.999 on the brakes' friction loss: under 1 mm/s).
      m->geom_solimp[mjNIMP * w.geom + 0] = 0.99;
      m->geom_solimp[mjNIMP * w.geom + 1] = 0.99;
      if (w.dof >= 0) {
        m->dof_solimp[mjNIMP * w.dof + 0] = 0.999;
        m->dof_solimp[mjNIMP * w.dof + 1] = 0.999;
      }
      w.rolling = t.rolling_resistance * w.load * m->geom_size[3 * w.geom];
      if (w.dof >= 0) m->dof_frictionloss[w.dof] = w.rolling + (braking_ ? w.brake : 0.0);
    }
  }

  /// A geom touching the ground below the base: its hinge's dof (-1: none),
  /// its static load [N], its rolling-resistance torque [N m] and its brake
  /// torque [N m] (the servo's torque limit; 0 for an undriven wheel).
  struct Wheel {
    int geom{-1};
    int dof{-1};
    double load{0};
    double rolling{0};
    double brake{0};
  };

  static bool at_rest(const std::array<S, N>& a) noexcept {
    if constexpr (car) {
      return std::abs(double(a[0])) < 1e-3;
    } else {
      for (const S v : a) {
        if (!(std::abs(double(v)) < 1e-3)) return false;
      }
      return true;
    }
  }

  void set_brakes(bool on) {
    if (on == braking_) return;
    braking_ = on;
    for (const Wheel& w : wheel_geoms_) {
      if (w.dof >= 0) m_->dof_frictionloss[w.dof] = w.rolling + (on ? w.brake : 0.0);
    }
  }

  struct Servo {
    int actuator{-1};
    int dof{-1};
    int qpos{-1};
  };

  double mean_speed(const std::vector<Servo>& side) const noexcept {
    double s = 0;
    for (const Servo& w : side) s += d_->qvel[w.dof];
    return side.empty() ? 0.0 : s / double(side.size());
  }

  void set_wheels(double v_left, double v_right) {
    for (const Servo& w : left_) d_->ctrl[w.actuator] = v_left / radius_;
    for (const Servo& w : right_) d_->ctrl[w.actuator] = v_right / radius_;
  }

  void set_steering(double steer) {
    // Ackermann angles of the two front wheels for the bicycle's curvature.
    const double k = std::tan(steer) / wheelbase_;
    d_->ctrl[steer_l_.actuator] = std::atan2(wheelbase_ * k, 1 - 0.5 * k * track_);
    d_->ctrl[steer_r_.actuator] = std::atan2(wheelbase_ * k, 1 + 0.5 * k * track_);
  }

  void apply(const std::array<S, N>& a) {
    if constexpr (std::is_same<Model, SkidSteer<S>>::value) {
      set_wheels(double(a[0]), double(a[1]));
    } else if constexpr (std::is_same<Model, Unicycle<S>>::value) {
      const auto w = params_.drive.truth.to_wheels(Command::from_array(a));
      set_wheels(double(w.left), double(w.right));
    } else {
      // Rear-wheel drive with an electronic differential (no scrub in turns).
      const double v = double(a[0]), k = std::tan(double(a[1])) / wheelbase_;
      set_wheels(v * (1 - 0.5 * k * track_), v * (1 + 0.5 * k * track_));
      set_steering(double(a[1]));
    }
  }

  void read_state() {
    const mjtNum* q = d_->qpos + qpos0_;
    mjtNum R[9];
    mju_quat2Mat(R, q + 3);
    x_.pose = {static_cast<S>(q[0]), static_cast<S>(q[1]), static_cast<S>(std::atan2(R[3], R[0]))};
    // Free joint: linear velocity in the world frame, angular in the body's.
    const mjtNum* v = d_->qvel + qvel0_;
    const double vx = R[0] * v[0] + R[3] * v[1] + R[6] * v[2];
    const double vy = R[1] * v[0] + R[4] * v[1] + R[7] * v[2];
    twist_ = {static_cast<S>(vx), static_cast<S>(vy), static_cast<S>(v[5])};
    if constexpr (car) {
      x_.steer = static_cast<S>(0.5 * (d_->qpos[steer_l_.qpos] + d_->qpos[steer_r_.qpos]));
    }
  }

  void measure() {
    WheelObservation<S> wh{};
    if constexpr (!car) wh = wheels();
    meas_ = sensors_.measure(params_.drive, time_, x_.pose, twist_, steering_of(x_), wh);
  }

  MujocoParams<Model> params_{};
  std::unique_ptr<mjModel, mujoco_detail::MjModelFree> m_;
  std::unique_ptr<mjData, mujoco_detail::MjDataFree> d_;
  int base_{-1};
  int qpos0_{0};
  int qvel0_{0};
  double radius_{0.1};
  double wheelbase_{0};
  double track_{0};
  std::vector<Servo> left_, right_;
  std::vector<Wheel> wheel_geoms_;
  Servo steer_l_{}, steer_r_{};
  int substeps_{1};
  int bad_{0};
  bool braking_{false};
  std::string error_;
  S dt_{S(0.02)};
  State x_{};
  Twist2<S> twist_{};
  plant_detail::DriveChain<Model> drive_;
  plant_detail::Sensors<S> sensors_;
  Measurement<S> meas_{};
  S time_{0};
  long steps_{0};
};

/// The physics plant of a scenario: its drive (the true model's limits, the
/// lags, delay, noise, seed and pose jumps), start pose and control rate,
/// on `vehicle` (a file, see vehicle_file()) and `ground`. The scenario's
/// kinematic slip and terrain changes are dropped: the contacts make them.
template <class Model>
Result<MujocoPlant<Model>> physics_plant(const Scenario<Model>& sc, const std::string& vehicle, const Ground& ground = {},
                                         double payload = 0) {
  MujocoParams<Model> mp;
  mp.drive = sc.plant;
  mp.drive.slip_x = mp.drive.slip_y = 0;
  mp.drive.changes.clear();
  mp.vehicle = vehicle;
  mp.ground = ground;
  mp.payload = payload;
  return MujocoPlant<Model>::create(std::move(mp), sc.plant.truth.make_state(sc.start),
                                    typename Model::Scalar(1) / sc.rate_hz);
}

}  // namespace sim
}  // namespace pathctl
