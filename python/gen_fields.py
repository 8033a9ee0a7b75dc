#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Generate the field lists of pathctl's parameter structures from the
headers, so that every field is bound under its C++ name with its
documentation comment (units included) and none can be forgotten: the
Python bindings and the JSON reader of Params (pathctl/tune/params_json.hpp)
use them. The output is committed as include/pathctl/tune/fields.hpp; the
test fields_header_current fails when it is not what this script writes.

Usage: gen_fields.py <include dir> <output header>

For each entry of STRUCTS the named structure is found in its header and
each data member declared at its top level (``Type name{default};`` or
``Type name;``) becomes ``b.field("name", &P::name, "doc")`` in a template
function ``fields_<Id>(b)``. The doc is the member's ``///<`` comment, or
the ``///`` lines just above it. Methods, nested types and static members
are skipped. An entry whose structure has no members is an error.
"""
import re
import sys

# (id, header below include/pathctl, enclosing class or None, struct name)
STRUCTS = [
    ("Vec2", "core/types.hpp", None, "Vec2"),
    ("Pose2", "core/types.hpp", None, "Pose2"),
    ("Twist2", "core/types.hpp", None, "Twist2"),
    ("ObstacleObservation", "core/contract.hpp", None, "ObstacleObservation"),
    ("TargetObservation", "core/contract.hpp", None, "TargetObservation"),
    ("WheelObservation", "core/contract.hpp", None, "WheelObservation"),
    ("Observation", "core/contract.hpp", None, "Observation"),
    ("Diagnostics", "core/contract.hpp", None, "Diagnostics"),
    ("PathPoint", "path/polyline.hpp", None, "PathPoint"),
    ("PathSample", "path/polyline.hpp", None, "PathSample"),
    ("PolylineOptions", "path/polyline.hpp", None, "PolylineOptions"),
    ("ProjectionParams", "path/projection.hpp", None, "ProjectionParams"),
    ("ProjectionHint", "path/projection.hpp", None, "ProjectionHint"),
    ("Projection", "path/projection.hpp", None, "Projection"),
    ("ShapeOptions", "path/shapes.hpp", None, "ShapeOptions"),
    ("GoalApproach", "speed/goal.hpp", None, "GoalApproach"),
    ("TightTurn", "speed/cruise.hpp", None, "TightTurn"),
    ("Cruise", "speed/cruise.hpp", None, "Cruise"),
    ("ObstacleFactor", "speed/obstacle_factor.hpp", None, "ObstacleFactor"),
    ("HbzGains", "detail/hbz_law.hpp", None, "HbzGains"),
    ("PidParams", "control/pid.hpp", "Pid", "Params"),
    ("IcrEkfParams", "estimate/icr_ekf.hpp", "IcrEkf", "Params"),
    ("IcrParams", "model/skid_steer.hpp", None, "IcrParams"),
    ("SkidSteerLimits", "model/skid_steer.hpp", "SkidSteer", "Limits"),
    ("TreadSpeeds", "model/skid_steer.hpp", None, "TreadSpeeds"),
    ("UnicycleParams", "model/unicycle.hpp", "Unicycle", "Params"),
    ("UnicycleLimits", "model/unicycle.hpp", "Unicycle", "Limits"),
    ("UnicycleCommand", "model/unicycle.hpp", None, "UnicycleCommand"),
    ("SteeredParams", "model/bicycle.hpp", "SteeredModel", "Params"),
    ("SteeredLimits", "model/bicycle.hpp", "SteeredModel", "Limits"),
    ("SteeredState", "model/bicycle.hpp", "SteeredModel", "State"),
    ("SteerCommand", "model/bicycle.hpp", None, "SteerCommand"),
    ("OmniLimits", "model/omni.hpp", "Omni", "Limits"),
    ("OmniCommand", "model/omni.hpp", None, "OmniCommand"),
    ("Footprint", "world/footprint.hpp", None, "Footprint"),
    ("Obstacle", "sim/world.hpp", None, "Obstacle"),
    ("PurePursuitParams", "control/pure_pursuit.hpp", None, "PurePursuitParams"),
    ("StanleyParams", "control/stanley.hpp", None, "StanleyParams"),
    ("HbzParams", "control/hbz.hpp", None, "HbzParams"),
    ("HbzDynamicParams", "control/hbz_dynamic.hpp", None, "HbzDynamicParams"),
    ("HbzFollowParams", "control/hbz_follow.hpp", None, "HbzFollowParams"),
    ("SlpinlParams", "control/slpinl.hpp", None, "SlpinlParams"),
    ("PbrParams", "control/pbr.hpp", None, "PbrParams"),
    ("InputScalingParams", "control/input_scaling.hpp", None, "InputScalingParams"),
    ("OrthExpParams", "control/orth_exp.hpp", None, "OrthExpParams"),
    ("AckermannPidParams", "control/ackermann_pid.hpp", None, "AckermannPidParams"),
    ("OfcParams", "control/ofc.hpp", None, "OfcParams"),
    ("DwaParams", "control/dwa.hpp", None, "DwaParams"),
    ("PotentialFieldParams", "control/potential_field.hpp", None, "PotentialFieldParams"),
    ("PlannerWeights", "plan/local_planner.hpp", None, "PlannerWeights"),
    ("LocalPlannerParams", "plan/local_planner.hpp", "LocalPlanner", "Params"),
    ("KinematicAStarParams", "plan/grid_planner.hpp", "KinematicAStar", "Params"),
    ("PlannedFollowerParams", "compose/planned_follower.hpp", "PlannedFollower", "Params"),
    ("TargetFollowerParams", "compose/target_follower.hpp", "TargetFollower", "Params"),
    ("PoseJump", "sim/plant.hpp", None, "PoseJump"),
    ("PlantParams", "sim/plant.hpp", None, "PlantParams"),
    ("Measurement", "sim/plant.hpp", None, "Measurement"),
    ("Metrics", "sim/runner.hpp", None, "Metrics"),
    ("RunConfig", "sim/runner.hpp", None, "RunConfig"),
    ("Scenario", "sim/scenarios.hpp", None, "Scenario"),
    ("IcrLogSample", "estimate/icr_fit.hpp", None, "IcrLogSample"),
    ("IcrFitOptions", "estimate/icr_fit.hpp", None, "IcrFitOptions"),
    ("IcrFitResult", "estimate/icr_fit.hpp", None, "IcrFitResult"),
    ("ManoeuvreStep", "sim/calibration.hpp", None, "ManoeuvreStep"),
    ("TuneGain", "tune/law.hpp", None, "Gain"),
    ("TuneObjective", "tune/tune.hpp", None, "Objective"),
    ("TuneOptions", "tune/tune.hpp", None, "TuneOptions"),
    ("TuneRunFigures", "tune/tune.hpp", None, "RunFigures"),
    ("TuneEvaluation", "tune/tune.hpp", None, "Evaluation"),
    ("TuneResult", "tune/tune.hpp", None, "TuneResult"),
]

MEMBER = re.compile(
    r"^(?P<type>(?:typename\s+)?[A-Za-z_](?:[\w:<>, ]*?[\w>])?)\s+(?P<name>[A-Za-z_]\w*)"
    r"\s*(?:\{.*\}|=\s*[^;]*|\[[^\]]*\](?:\{.*\})?)?;\s*(?://[/<]*\s*(?P<doc>.*))?$")
SKIP = ("static ", "using ", "return ", "friend ", "template", "constexpr ", "typedef ", "enum ", "struct ",
        "class ", "//", "}", "public:", "private:", "protected:")


def find_block(lines, enclosing, name):
    start = 0
    if enclosing:
        pat = re.compile(r"^\s*(class|struct)\s+%s\b[^;]*\{?\s*$" % re.escape(enclosing))
        start = next((i for i, l in enumerate(lines) if pat.match(l)), None)
        if start is None:
            raise SystemExit("gen_fields: no class %s" % enclosing)
    pat = re.compile(r"^(\s*)struct\s+%s\s*(:[^{]*)?\{\s*$" % re.escape(name))
    for i in range(start, len(lines)):
        m = pat.match(lines[i])
        if m:
            indent = m.group(1)
            for j in range(i + 1, len(lines)):
                if lines[j].startswith(indent + "};"):
                    return indent + "  ", lines[i + 1:j]
            break
    raise SystemExit("gen_fields: no struct %s%s" % (enclosing + "::" if enclosing else "", name))


def members(indent, body):
    out, doc_above, depth = [], [], 0
    for raw in body:
        line = raw.rstrip("\n")
        if depth == 0 and line.startswith(indent) and not line.startswith(indent + " "):
            text = line.strip()
            if text.startswith("///") and not text.startswith("///<"):
                doc_above.append(text[3:].strip())
                continue
            if not text.startswith(SKIP) and "(" not in text.split("//")[0].split("{")[0].split("=")[0]:
                m = MEMBER.match(text)
                if m:
                    doc = m.group("doc") or " ".join(doc_above)
                    out.append((m.group("name"), doc.strip()))
            doc_above = []
        depth += raw.count("{") - raw.count("}")
        if depth < 0:
            depth = 0
    return out


def cstr(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def main():
    inc, out_path = sys.argv[1], sys.argv[2]
    cache = {}
    parts = ["// SPDX-License-Identifier: MIT",
             "// Generated by python/gen_fields.py from include/pathctl: do not edit (run",
             "// `python3 python/gen_fields.py include include/pathctl/tune/fields.hpp`).",
             "// For each parameter or data structure, fields_<Id>(b) calls",
             "// b.field(name, &Struct::member, doc) for every data member, where",
             "// B::type is the structure: the Python bindings and the JSON reader of",
             "// Params (pathctl/tune/params_json.hpp) are such binders. Needs nothing.",
             "#pragma once", "",
             "namespace pathctl {",
             "/// Field lists of pathctl's structures (generated by python/gen_fields.py).",
             "namespace fields {", ""]
    for ident, header, enclosing, name in STRUCTS:
        if header not in cache:
            with open("%s/pathctl/%s" % (inc, header), encoding="utf-8") as f:
                cache[header] = f.read().split("\n")
        indent, body = find_block(cache[header], enclosing, name)
        fields = members(indent, body)
        if not fields:
            raise SystemExit("gen_fields: no members in %s" % ident)
        parts.append("/// The fields of %s (%s)." % ((enclosing + "::" if enclosing else "") + name, header))
        parts.append("template <class B>\nvoid fields_%s(B& b) {" % ident)
        parts.append("  using P = typename B::type;")
        for n, d in fields:
            parts.append("  b.field(%s, &P::%s, %s);" % (cstr(n), n, cstr(d)))
        parts.append("}\n")
    parts += ["}  // namespace fields", "}  // namespace pathctl", ""]
    with open(out_path, "w", encoding="utf-8") as f:
        f.write("\n".join(parts))


if __name__ == "__main__":
    main()
