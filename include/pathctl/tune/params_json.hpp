// SPDX-License-Identifier: MIT
// pathctl - a law's Params read from JSON, with validation (issue 17.3):
// the files that `python3 -m pathctl.tune_robot` exports (<law>.json:
// {"family": "Stanley", "model": "bicycle", "params": {...}}, other keys
// ignored), or a bare params object written by hand. Every field is named
// as in C++ (nested structures as objects, enums by enumerator name); the
// field lists come from pathctl/tune/fields.hpp, which python/gen_fields.py
// generates from the headers, so a new field is readable without a change
// here.
//
//   Stanley<Bicycle<double>>::Params p;  // the defaults; the file's fields replace them
//   const tune::ParamsRead r = tune::load_params<Stanley<Bicycle<double>>>("tuned/stanley.json", p);
//   if (!r.ok()) std::fprintf(stderr, "%s\n", r.message.c_str());  // names the file, line and field
//
// A field that the file leaves out keeps its value in `p`. An unknown field,
// a value of the wrong type, an enumerator that does not exist, a number
// beyond the field's type, a file for another law or another model, and
// Params that fail their own validate() are errors; then `p` is unchanged.
// Host-side configuration code (it allocates); NLopt is not needed.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "pathctl/control/ackermann_pid.hpp"
#include "pathctl/control/hbz.hpp"
#include "pathctl/control/input_scaling.hpp"
#include "pathctl/control/orth_exp.hpp"
#include "pathctl/control/pbr.hpp"
#include "pathctl/control/pure_pursuit.hpp"
#include "pathctl/control/slpinl.hpp"
#include "pathctl/control/stanley.hpp"
#include "pathctl/core/validation.hpp"
#include "pathctl/model/bicycle.hpp"
#include "pathctl/model/omni.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/model/unicycle.hpp"
#include "pathctl/tune/fields.hpp"
#include "pathctl/tune/json.hpp"

namespace pathctl {
namespace tune {

/// The enumerators of an enum as they are written in JSON (their C++
/// names), for the enums that appear in the readable Params.
template <class E>
struct EnumNames;
/// SpeedSource's enumerators.
template <>
struct EnumNames<SpeedSource> {
  /// (name, value) pairs.
  static std::vector<std::pair<const char*, SpeedSource>> list() {
    return {{"measured", SpeedSource::measured}, {"commanded", SpeedSource::commanded}};
  }
};
/// TightTurnMode's enumerators.
template <>
struct EnumNames<TightTurnMode> {
  /// (name, value) pairs.
  static std::vector<std::pair<const char*, TightTurnMode>> list() {
    return {{"cut", TightTurnMode::cut}, {"stop", TightTurnMode::stop}};
  }
};
/// OmegaSource's enumerators.
template <>
struct EnumNames<OmegaSource> {
  /// (name, value) pairs.
  static std::vector<std::pair<const char*, OmegaSource>> list() {
    return {{"implicit", OmegaSource::implicit},
            {"previous_command", OmegaSource::previous_command},
            {"measured", OmegaSource::measured}};
  }
};
/// HeadingMode's enumerators.
template <>
struct EnumNames<HeadingMode> {
  /// (name, value) pairs.
  static std::vector<std::pair<const char*, HeadingMode>> list() {
    return {{"fixed", HeadingMode::fixed}, {"along_path", HeadingMode::along_path}, {"look_at", HeadingMode::look_at}};
  }
};

/// The field list of a structure nested in a readable Params (a
/// specialisation per structure; fields_<Id> of pathctl/tune/fields.hpp).
template <class T>
struct StructFields;
/// Vec2's fields.
template <class S>
struct StructFields<Vec2<S>> {
  /// Calls b.field for every field.
  template <class B>
  static void apply(B& b) { fields::fields_Vec2(b); }
};
/// ProjectionParams' fields.
template <class S>
struct StructFields<ProjectionParams<S>> {
  /// Calls b.field for every field.
  template <class B>
  static void apply(B& b) { fields::fields_ProjectionParams(b); }
};
/// GoalApproach's fields.
template <class S>
struct StructFields<GoalApproach<S>> {
  /// Calls b.field for every field.
  template <class B>
  static void apply(B& b) { fields::fields_GoalApproach(b); }
};
/// TightTurn's fields.
template <class S>
struct StructFields<TightTurn<S>> {
  /// Calls b.field for every field.
  template <class B>
  static void apply(B& b) { fields::fields_TightTurn(b); }
};
/// Cruise's fields.
template <class S>
struct StructFields<Cruise<S>> {
  /// Calls b.field for every field.
  template <class B>
  static void apply(B& b) { fields::fields_Cruise(b); }
};
/// HbzGains' fields.
template <class S>
struct StructFields<detail::HbzGains<S>> {
  /// Calls b.field for every field.
  template <class B>
  static void apply(B& b) { fields::fields_HbzGains(b); }
};
/// Pid::Params' fields (double).
template <>
struct StructFields<Pid<double>::Params> {
  /// Calls b.field for every field.
  template <class B>
  static void apply(B& b) { fields::fields_PidParams(b); }
};
/// Pid::Params' fields (float).
template <>
struct StructFields<Pid<float>::Params> {
  /// Calls b.field for every field.
  template <class B>
  static void apply(B& b) { fields::fields_PidParams(b); }
};
/// IcrEkf::Params' fields (double).
template <>
struct StructFields<IcrEkf<double>::Params> {
  /// Calls b.field for every field.
  template <class B>
  static void apply(B& b) { fields::fields_IcrEkfParams(b); }
};
/// IcrEkf::Params' fields (float).
template <>
struct StructFields<IcrEkf<float>::Params> {
  /// Calls b.field for every field.
  template <class B>
  static void apply(B& b) { fields::fields_IcrEkfParams(b); }
};

/// A law whose Params can be read from JSON: its family name (as the
/// exporter writes it) and its Params' field list.
template <class Controller>
struct LawFields;
#define PATHCTL_LAW_FIELDS_(Law, Id)                      \
  /** Law's family name and Params fields. */             \
  template <class M>                                      \
  struct LawFields<Law<M>> {                              \
    static constexpr const char* family = #Law; /**< e.g. "Stanley" */ \
    /** Calls b.field for every field of the Params. */   \
    template <class B>                                    \
    static void apply(B& b) { fields::Id(b); }            \
  };
PATHCTL_LAW_FIELDS_(PurePursuit, fields_PurePursuitParams)
PATHCTL_LAW_FIELDS_(Stanley, fields_StanleyParams)
PATHCTL_LAW_FIELDS_(Hbz, fields_HbzParams)
PATHCTL_LAW_FIELDS_(Slpinl, fields_SlpinlParams)
PATHCTL_LAW_FIELDS_(Pbr, fields_PbrParams)
PATHCTL_LAW_FIELDS_(InputScaling, fields_InputScalingParams)
PATHCTL_LAW_FIELDS_(OrthExp, fields_OrthExpParams)
PATHCTL_LAW_FIELDS_(AckermannPid, fields_AckermannPidParams)
#undef PATHCTL_LAW_FIELDS_

/// The model kind as the exporter writes it ("model" of the file).
template <class Model>
struct ModelKind;
/// SkidSteer's kind.
template <class S>
struct ModelKind<SkidSteer<S>> {
  static constexpr const char* name = "skid_steer";  ///< as in the file
};
/// Unicycle's kind.
template <class S>
struct ModelKind<Unicycle<S>> {
  static constexpr const char* name = "unicycle";  ///< as in the file
};
/// Bicycle's kind.
template <class S>
struct ModelKind<Bicycle<S>> {
  static constexpr const char* name = "bicycle";  ///< as in the file
};
/// BiSteer's kind.
template <class S>
struct ModelKind<BiSteer<S>> {
  static constexpr const char* name = "bi_steer";  ///< as in the file
};
/// Omni's kind.
template <class S>
struct ModelKind<Omni<S>> {
  static constexpr const char* name = "omni";  ///< as in the file
};

/// Outcome of reading Params: ok, or a message naming the file, the line
/// and the field ("tuned/stanley.json:7: params.cruise.speeed: not a field
/// of Stanley's Params (fields: ...)").
struct ParamsRead {
  std::string message;  ///< empty when the Params were read and are valid
  /// True when the Params were read and are valid.
  bool ok() const noexcept { return message.empty(); }
};

namespace json_detail {

// The model of a law Law<Model>.
template <class C>
struct ModelOf;
template <template <class> class L, class M>
struct ModelOf<L<M>> {
  using type = M;
};

template <class T, class = void>
struct has_struct_fields : std::false_type {};
template <class T>
struct has_struct_fields<T, std::void_t<decltype(sizeof(StructFields<T>))>> : std::true_type {};

// Applies the members of a JSON object to a structure P through its field
// list (apply: a StructFields or LawFields apply()), field by field; the
// first problem is kept in `error`.
template <class P, class Apply>
bool read_struct(P& target, const JsonValue& obj, const std::string& where, const std::string& path,
                 const char* owner, Apply apply, std::string& error);

template <class M>
bool read_value(M& dst, const JsonValue& v, const std::string& where, const std::string& path, std::string& error) {
  auto bad = [&](const std::string& what) {
    error = where + ":" + std::to_string(v.line) + ": " + path + ": " + what;
    return false;
  };
  if constexpr (std::is_same<M, bool>::value) {
    if (v.kind != JsonValue::Kind::boolean) return bad("expected true or false");
    dst = v.boolean;
  } else if constexpr (std::is_floating_point<M>::value) {
    if (v.kind != JsonValue::Kind::number) return bad("expected a number");
    if (std::abs(v.number) > double(std::numeric_limits<M>::max())) return bad("beyond the range of the field's type");
    dst = static_cast<M>(v.number);
  } else if constexpr (std::is_integral<M>::value) {
    if (v.kind != JsonValue::Kind::number) return bad("expected a whole number");
    if (std::floor(v.number) != v.number) return bad("expected a whole number");
    if (v.number < double(std::numeric_limits<M>::lowest()) || v.number > double(std::numeric_limits<M>::max())) {
      return bad("beyond the range of the field's type");
    }
    dst = static_cast<M>(v.number);
  } else if constexpr (std::is_enum<M>::value) {
    std::string options;
    for (const auto& e : EnumNames<M>::list()) {
      if (v.kind == JsonValue::Kind::string && v.string == e.first) {
        dst = e.second;
        return true;
      }
      options += options.empty() ? e.first : std::string(", ") + e.first;
    }
    return bad(v.kind == JsonValue::Kind::string ? "'" + v.string + "' is not one of " + options
                                                 : "expected one of " + options + " (a string)");
  } else {
    static_assert(has_struct_fields<M>::value,
                  "pathctl::tune::params_json: a field of this type has no StructFields specialisation");
    if (v.kind != JsonValue::Kind::object) return bad("expected an object");
    return read_struct(dst, v, where, path, path.c_str(), [](auto& b) { StructFields<M>::apply(b); }, error);
  }
  return true;
}

// The binder the generated fields_<Id>(b) functions call.
template <class P>
class Binder {
 public:
  using type = P;
  Binder(P& target, const JsonValue& obj, const std::string& where, const std::string& path, std::string& error)
      : target_(target), obj_(obj), where_(where), path_(path), error_(error) {}

  template <class M>
  void field(const char* name, M P::*member, const char* /*doc*/) {
    names_.emplace_back(name);
    if (!error_.empty()) return;
    if (const JsonValue* v = obj_.find(name)) {
      read_value(target_.*member, *v, where_, path_ + "." + name, error_);
    }
  }
  const std::vector<std::string>& names() const { return names_; }

 private:
  P& target_;
  const JsonValue& obj_;
  const std::string& where_;
  const std::string& path_;
  std::string& error_;
  std::vector<std::string> names_;
};

template <class P, class Apply>
bool read_struct(P& target, const JsonValue& obj, const std::string& where, const std::string& path,
                 const char* owner, Apply apply, std::string& error) {
  Binder<P> b(target, obj, where, path, error);
  apply(b);
  if (!error.empty()) return false;
  for (const auto& m : obj.object) {
    bool known = false;
    for (const auto& n : b.names()) known = known || n == m.first;
    if (!known) {
      std::string list;
      for (const auto& n : b.names()) list += (list.empty() ? "" : ", ") + n;
      error = where + ":" + std::to_string(m.second.line) + ": " + path + "." + m.first + ": not a field of " + owner +
              " (fields: " + list + ")";
      return false;
    }
  }
  return true;
}

}  // namespace json_detail

/// Reads `Controller`'s Params from JSON text into `out`. The text is a file
/// of the exporter ({"family", "model", "params": {...}}: family and model
/// must be Controller's) or a bare object of Params fields. Fields left out
/// keep their value in `out`; on any error `out` is unchanged and the
/// message names `where` (e.g. the file name), the line and the field.
template <class Controller>
ParamsRead params_from_json(const std::string& text, typename Controller::Params& out,
                            const std::string& where = "<json>") {
  using Fields = LawFields<Controller>;
  using Model = typename json_detail::ModelOf<Controller>::type;
  ParamsRead r;
  JsonValue doc;
  std::string error;
  if (!parse_json(text, doc, error)) {
    r.message = where + ": " + error;
    return r;
  }
  if (doc.kind != JsonValue::Kind::object) {
    r.message = where + ": expected a JSON object";
    return r;
  }
  const JsonValue* params = &doc;
  std::string path = "params";
  if (const JsonValue* p = doc.find("params")) {
    const JsonValue* family = doc.find("family");
    const JsonValue* model = doc.find("model");
    if (!family || family->kind != JsonValue::Kind::string || family->string != Fields::family) {
      r.message = where + ": 'family' must be \"" + std::string(Fields::family) + "\" for these Params" +
                  (family && family->kind == JsonValue::Kind::string ? " (the file has \"" + family->string + "\")" : "");
      return r;
    }
    if (!model || model->kind != JsonValue::Kind::string || model->string != ModelKind<Model>::name) {
      r.message = where + ": 'model' must be \"" + std::string(ModelKind<Model>::name) + "\" for these Params" +
                  (model && model->kind == JsonValue::Kind::string ? " (the file has \"" + model->string + "\")" : "");
      return r;
    }
    if (p->kind != JsonValue::Kind::object) {
      r.message = where + ":" + std::to_string(p->line) + ": params: expected an object";
      return r;
    }
    params = p;
  }
  typename Controller::Params tmp = out;
  const std::string owner = std::string(Fields::family) + "'s Params";
  if (!json_detail::read_struct(tmp, *params, where, path, owner.c_str(), [](auto& b) { Fields::apply(b); }, error)) {
    r.message = error;
    return r;
  }
  const Validation v = tmp.validate();
  if (!v.ok()) {
    r.message = where + ": " + to_error(v).message;
    return r;
  }
  out = tmp;
  return r;
}

/// Reads `Controller`'s Params from the JSON file `path` (see
/// params_from_json); a file that cannot be read is an error naming it.
template <class Controller>
ParamsRead load_params(const std::string& path, typename Controller::Params& out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return {path + ": cannot open the file"};
  std::ostringstream text;
  text << f.rdbuf();
  return params_from_json<Controller>(text.str(), out, path);
}

namespace json_detail {

// A number as JSON: the shortest text that reads back to the same value.
template <class M>
std::string number_text(M x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string t(buf, r.ptr);
  // to_chars writes integers without a '.', which JSON reads back the same.
  return t;
}

template <class P, class Apply>
void write_struct(const P& p, Apply apply, int indent, std::string& out);

template <class M>
void write_value(const M& v, int indent, std::string& out) {
  if constexpr (std::is_same<M, bool>::value) {
    out += v ? "true" : "false";
  } else if constexpr (std::is_floating_point<M>::value) {
    out += std::isfinite(v) ? number_text(v) : std::string("null");  // JSON has no inf / NaN
  } else if constexpr (std::is_integral<M>::value) {
    out += std::to_string(v);
  } else if constexpr (std::is_enum<M>::value) {
    const char* name = "";
    for (const auto& e : EnumNames<M>::list()) {
      if (e.second == v) name = e.first;
    }
    out += std::string("\"") + name + "\"";
  } else {
    write_struct(v, [](auto& b) { StructFields<M>::apply(b); }, indent, out);
  }
}

// The binder that writes the fields of a structure.
template <class P>
class Writer {
 public:
  using type = P;
  Writer(const P& p, int indent, std::string& out) : p_(p), indent_(indent), out_(out) {}
  template <class M>
  void field(const char* name, M P::*member, const char* /*doc*/) {
    out_ += first_ ? "\n" : ",\n";
    first_ = false;
    out_ += std::string(std::size_t(indent_ + 2), ' ') + "\"" + name + "\": ";
    write_value(p_.*member, indent_ + 2, out_);
  }
  void close() { out_ += "\n" + std::string(std::size_t(indent_), ' ') + "}"; }

 private:
  const P& p_;
  int indent_;
  std::string& out_;
  bool first_{true};
};

template <class P, class Apply>
void write_struct(const P& p, Apply apply, int indent, std::string& out) {
  out += "{";
  Writer<P> w(p, indent, out);
  apply(w);
  w.close();
}

}  // namespace json_detail

/// `Controller`'s Params as JSON in the exporter's form ({"family",
/// "model", "params": {...}}, every field, enums by name, numbers in the
/// shortest form that reads back exactly), which params_from_json and
/// pathctl.tune_robot.load_params read back. Non-finite numbers (which
/// validate() rejects) are written as null.
template <class Controller>
std::string params_to_json(const typename Controller::Params& p) {
  using Fields = LawFields<Controller>;
  using Model = typename json_detail::ModelOf<Controller>::type;
  std::string out = std::string("{\n  \"family\": \"") + Fields::family + "\",\n  \"model\": \"" +
                    ModelKind<Model>::name + "\",\n  \"params\": ";
  json_detail::write_struct(p, [](auto& b) { Fields::apply(b); }, 2, out);
  out += "\n}\n";
  return out;
}

/// Writes params_to_json(p) to the file `path`; false when it cannot be written.
template <class Controller>
bool save_params(const std::string& path, const typename Controller::Params& p) {
  std::ofstream f(path, std::ios::binary);
  f << params_to_json<Controller>(p);
  return static_cast<bool>(f);
}

}  // namespace tune
}  // namespace pathctl
