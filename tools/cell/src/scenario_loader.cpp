// Scenario YAML -> Scenario, with "FILE:LINE: field: message" errors. yaml-cpp throws; every
// exception stops here and becomes an error string.
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "cfik_cell/arm_registry.hpp"
#include "cfik_cell/scenario.hpp"

namespace cfik::cell {
namespace {

struct LoadError : std::runtime_error {
  LoadError(int line_, std::string field_, const std::string& what)
      : std::runtime_error(what), line(line_), field(std::move(field_)) {}
  int line;
  std::string field;
};

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

[[noreturn]] void fail(const YAML::Node& n, const std::string& field, const std::string& what) {
  throw LoadError(line_of(n), field, what);
}

// A mapping with only these keys, each once: a misspelt or repeated field is an error, not a
// silently ignored or overwritten value (yaml-cpp itself keeps the first of two equal keys).
void check_map(const YAML::Node& n, const std::string& field, std::initializer_list<const char*> allowed) {
  if (!n.IsMap()) fail(n, field.empty() ? "file" : field, "expected a mapping");
  std::set<std::string> seen;
  for (const auto& kv : n) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
    const std::string where = field.empty() ? key : field + "." + key;
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) fail(kv.first, where, "unknown field");
    if (!seen.insert(key).second) fail(kv.first, where, "given twice");
  }
}

// An optional section such as humans or boxes must be a list (possibly empty).
void require_list(const YAML::Node& n, const std::string& field) {
  if (!n.IsSequence()) fail(n, field, "expected a list");
}

YAML::Node need(const YAML::Node& parent, const char* key, const std::string& field) {
  if (!parent.IsMap()) fail(parent, field, "expected a mapping");
  YAML::Node n = parent[key];
  if (!n) fail(parent, field + "." + key, "missing required field");
  return n;
}

double number(const YAML::Node& n, const std::string& field) {
  if (!n.IsScalar()) fail(n, field, "expected a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(n, field, "expected a number, got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail(n, field, "expected a finite number");
  return v;
}

// A whole number in [lo, hi] (checked before the cast: a double outside int is undefined).
int integer(const YAML::Node& n, const std::string& field, int lo, int hi) {
  const double v = number(n, field);
  if (!(v >= lo && v <= hi) || v != std::floor(v)) {
    fail(n, field, "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

// A number in [lo, hi]; `unit` names the unit in the message.
double number_in(const YAML::Node& n, const std::string& field, double lo, double hi, const char* unit) {
  const double v = number(n, field);
  if (!(v >= lo && v <= hi)) {
    std::ostringstream os;
    os << "must be in [" << lo << ", " << hi << "]" << (unit[0] != '\0' ? " " : "") << unit;
    fail(n, field, os.str());
  }
  return v;
}

// A length (m) in (0, kMaxSizeM].
double size(const YAML::Node& n, const std::string& field) {
  const double v = number(n, field);
  if (!(v > 0.0 && v <= kMaxSizeM)) fail(n, field, "must be > 0 and at most " + std::to_string(static_cast<int>(kMaxSizeM)) + " m");
  return v;
}

double number_or(const YAML::Node& parent, const char* key, double fallback, const std::string& field) {
  YAML::Node n = parent[key];
  return n ? number(n, field + "." + key) : fallback;
}

std::string text(const YAML::Node& n, const std::string& field) {
  if (!n.IsScalar()) fail(n, field, "expected text");
  return n.Scalar();
}

// A name that becomes a file name (<arm>.csv), a CSV column and a pair name "<arm>-<other>":
// letters, digits and '_' only, so it needs no quoting anywhere and "a-b" pairs cannot collide.
std::string identifier(const YAML::Node& n, const std::string& field) {
  const std::string v = text(n, field);
  if (v.empty() || v.size() > 64) fail(n, field, "must have 1 to 64 characters");
  for (const char c : v) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) fail(n, field, "'" + v + "': use only letters, digits and '_'");
  }
  return v;
}

// A list of numbers (`length` of them unless 0), each in [lo, hi] (default: any finite one).
std::vector<double> numbers(const YAML::Node& n, const std::string& field, std::size_t length,
                            double lo = -std::numeric_limits<double>::infinity(),
                            double hi = std::numeric_limits<double>::infinity(), const char* unit = "") {
  if (!n.IsSequence()) fail(n, field, "expected a list");
  if (length != 0 && n.size() != length) {
    fail(n, field, "expected " + std::to_string(length) + " entries, got " + std::to_string(n.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(number_in(n[i], field + "[" + std::to_string(i) + "]", lo, hi, unit));
  return out;
}

Eigen::Vector3d vec3(const YAML::Node& n, const std::string& field, double bound, const char* unit) {
  const std::vector<double> v = numbers(n, field, 3, -bound, bound, unit);
  return {v[0], v[1], v[2]};
}

double coordinate(const YAML::Node& n, const std::string& field) { return number_in(n, field, -kMaxCoordinateM, kMaxCoordinateM, "m"); }
double angle(const YAML::Node& n, const std::string& field) { return number_in(n, field, -kMaxAngleRad, kMaxAngleRad, "rad"); }
double waypoint_time(const YAML::Node& n, const std::string& field) { return number_in(n, field, -kMaxTimeS, kMaxTimeS, "s"); }

// `waypoint`: the pose is part of a path waypoint, whose keys its caller checks (t too).
PoseSpec pose(const YAML::Node& n, const std::string& field, bool waypoint = false) {
  if (!n.IsMap()) fail(n, field, "expected a mapping {xyz: [..], rpy: [..]}");
  if (!waypoint) check_map(n, field, {"xyz", "rpy"});
  PoseSpec p;
  if (n["xyz"]) p.xyz = vec3(n["xyz"], field + ".xyz", kMaxCoordinateM, "m");
  if (n["rpy"]) p.rpy = vec3(n["rpy"], field + ".rpy", kMaxAngleRad, "rad");
  return p;
}

void check_times(const YAML::Node& list, const std::vector<double>& times, const std::string& field) {
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) fail(list[i], field + "[" + std::to_string(i) + "].t", "waypoint times must increase");
  }
}

ArmSpec arm(const YAML::Node& n, const std::string& field) {
  check_map(n, field, {"name", "model", "avoidance_set", "clearance_set", "mode", "base", "start_q", "lag_s", "max_ee_error_m", "path"});
  ArmSpec a;
  a.name = identifier(need(n, "name", field), field + ".name");
  a.model = text(need(n, "model", field), field + ".model");
  const ArmModelInfo* info = find_arm_model(a.model);
  if (info == nullptr) fail(n["model"], field + ".model", "unknown arm model '" + a.model + "' (" + arm_model_names() + ")");
  a.avoidance_set = text(need(n, "avoidance_set", field), field + ".avoidance_set");
  if (!info->has_avoidance_set(a.avoidance_set)) {
    fail(n["avoidance_set"], field + ".avoidance_set", "model " + a.model + " has no avoidance set '" + a.avoidance_set + "' (" + info->avoidance_set_names() + ")");
  }
  a.clearance_set = text(need(n, "clearance_set", field), field + ".clearance_set");
  if (info->find_sphere_set(a.clearance_set) == nullptr) {
    fail(n["clearance_set"], field + ".clearance_set", "model " + a.model + " has no sphere set '" + a.clearance_set + "'");
  }
  const std::string mode = text(need(n, "mode", field), field + ".mode");
  if (mode != "cfik" && mode != "plain") fail(n["mode"], field + ".mode", "expected 'cfik' or 'plain', got '" + mode + "'");
  a.cfik = mode == "cfik";
  if (n["base"]) a.base = pose(n["base"], field + ".base");
  a.start_q = numbers(need(n, "start_q", field), field + ".start_q", static_cast<std::size_t>(info->dof));
  for (int j = 0; j < info->dof; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    if (a.start_q[uj] < info->q_min[uj] || a.start_q[uj] > info->q_max[uj]) {
      fail(n["start_q"][uj], field + ".start_q[" + std::to_string(j) + "]", "outside the joint limits");
    }
  }
  a.lag_s = number_or(n, "lag_s", 0.0, field);
  if (!(a.lag_s >= 0 && a.lag_s <= 10)) fail(n["lag_s"], field + ".lag_s", "must be in [0, 10] s");
  a.max_ee_error_m = number_or(n, "max_ee_error_m", a.max_ee_error_m, field);
  if (!(a.max_ee_error_m > 0 && a.max_ee_error_m <= kMaxCoordinateM)) fail(n["max_ee_error_m"], field + ".max_ee_error_m", "must be > 0 and at most 1000 m");
  const YAML::Node path = need(n, "path", field);
  if (!path.IsSequence() || path.size() == 0) fail(path, field + ".path", "expected a non-empty list of waypoints");
  std::vector<double> times;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string wf = field + ".path[" + std::to_string(i) + "]";
    Waypoint w;
    check_map(path[i], wf, {"t", "q", "xyz", "rpy"});
    w.t_s = waypoint_time(need(path[i], "t", wf), wf + ".t");
    if (path[i]["q"] && (path[i]["xyz"] || path[i]["rpy"])) fail(path[i], wf, "a waypoint has either q or xyz / rpy, not both");
    if (path[i]["q"]) {
      w.q = numbers(path[i]["q"], wf + ".q", static_cast<std::size_t>(info->dof));
      for (int j = 0; j < info->dof; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        if (w.q[uj] < info->q_min[uj] || w.q[uj] > info->q_max[uj]) {
          fail(path[i]["q"][uj], wf + ".q[" + std::to_string(j) + "]", "outside the joint limits");
        }
      }
    } else if (path[i]["xyz"]) {
      w.pose = pose(path[i], wf, true);
    } else {
      fail(path[i], wf, "a waypoint needs either q: [...] or xyz: [...] (with optional rpy)");
    }
    times.push_back(w.t_s);
    a.path.push_back(w);
  }
  check_times(path, times, field + ".path");
  return a;
}

HumanSpec human(const YAML::Node& n, const std::string& field) {
  check_map(n, field, {"name", "avoidance_set", "clearance_set", "floor_z", "scale", "path"});
  HumanSpec h;
  h.name = identifier(need(n, "name", field), field + ".name");
  if (n["avoidance_set"]) h.avoidance_set = text(n["avoidance_set"], field + ".avoidance_set");
  if (n["clearance_set"]) h.clearance_set = text(n["clearance_set"], field + ".clearance_set");
  for (const std::string* s : {&h.avoidance_set, &h.clearance_set}) {
    if (*s != "coarse" && *s != "detailed") fail(n, field, "human sphere sets are 'coarse' or 'detailed', got '" + *s + "'");
  }
  if (n["floor_z"]) h.floor_z_m = coordinate(n["floor_z"], field + ".floor_z");
  h.scale = number_or(n, "scale", 1.0, field);
  if (!(h.scale > kMinHumanScale && h.scale < kMaxHumanScale)) fail(n["scale"], field + ".scale", "must be in (0.3, 2)");
  const YAML::Node path = need(n, "path", field);
  if (!path.IsSequence() || path.size() == 0) fail(path, field + ".path", "expected a non-empty list of waypoints");
  std::vector<double> times;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string wf = field + ".path[" + std::to_string(i) + "]";
    HumanWaypoint w;
    check_map(path[i], wf, {"t", "x", "y", "theta"});
    w.t_s = waypoint_time(need(path[i], "t", wf), wf + ".t");
    w.x_m = coordinate(need(path[i], "x", wf), wf + ".x");
    w.y_m = coordinate(need(path[i], "y", wf), wf + ".y");
    w.theta_rad = angle(need(path[i], "theta", wf), wf + ".theta");
    times.push_back(w.t_s);
    h.path.push_back(w);
  }
  check_times(path, times, field + ".path");
  return h;
}

// A [lo, hi] pair of the sweep block, both ends in [min, max] (a draw lo + u (hi - lo) must stay
// finite and mean something: dx_m [-1e308, 1e308] placed the person at infinity).
Range range(const YAML::Node& parent, const char* key, Range fallback, double min, double max, const char* unit) {
  const std::string field = std::string("sweep.") + key;
  YAML::Node n = parent[key];
  if (!n) return fallback;
  const std::vector<double> v = numbers(n, field, 2, min, max, unit);
  if (v[0] > v[1]) fail(n, field, "expected [lo, hi] with lo <= hi");
  return {v[0], v[1]};
}

SweepSpec sweep_spec(const YAML::Node& n) {
  check_map(n, "sweep", {"dx_m", "dy_m", "speed", "shift_s", "scale", "arm_time_scale", "arm_shift_s"});
  SweepSpec d;
  SweepSpec s;
  s.dx_m = range(n, "dx_m", d.dx_m, -kMaxCoordinateM, kMaxCoordinateM, "m");
  s.dy_m = range(n, "dy_m", d.dy_m, -kMaxCoordinateM, kMaxCoordinateM, "m");
  s.speed = range(n, "speed", d.speed, kMinSweepFactor, kMaxSweepFactor, "");
  s.shift_s = range(n, "shift_s", d.shift_s, -kMaxTimeS, kMaxTimeS, "s");
  // The draw replaces humans[].scale, so it has that field's range.
  s.scale = range(n, "scale", d.scale, kMinHumanScale, kMaxHumanScale, "");
  if (!(s.scale.lo > kMinHumanScale && s.scale.hi < kMaxHumanScale)) fail(n["scale"], "sweep.scale", "must be in (0.3, 2)");
  s.arm_time_scale = range(n, "arm_time_scale", d.arm_time_scale, kMinSweepFactor, kMaxSweepFactor, "");
  s.arm_shift_s = range(n, "arm_shift_s", d.arm_shift_s, -kMaxTimeS, kMaxTimeS, "s");
  return s;
}

Scenario scenario(const YAML::Node& root) {
  Scenario s;
  if (!root.IsMap()) fail(root, "file", "expected a mapping at the top level");
  check_map(root, "", {"name", "description", "rate_hz", "duration_s", "solver", "sweep", "arms", "humans", "static"});
  s.name = identifier(need(root, "name", ""), "name");
  if (root["description"]) s.description = text(root["description"], "description");
  s.rate_hz = number(need(root, "rate_hz", ""), "rate_hz");
  if (!(s.rate_hz >= kMinRateHz && s.rate_hz <= kMaxRateHz)) fail(root["rate_hz"], "rate_hz", "must be in [1, 10000]");
  s.duration_s = number(need(root, "duration_s", ""), "duration_s");
  if (!(s.duration_s > 0.0 && s.duration_s <= kMaxTimeS)) fail(root["duration_s"], "duration_s", "must be > 0 and at most 86400 s");
  if (!(cell_cycles(s.duration_s, s.rate_hz) <= kMaxCellCycles)) {
    fail(root["duration_s"], "duration_s", "duration_s x rate_hz is more than the 360001 cycles a run records (one hour at 100 Hz)");
  }
  if (YAML::Node p = root["solver"]) {
    check_map(p, "solver",
              {"tau_s", "gamma", "margin_m", "track_iterations", "track_fallback_iterations", "track_warm_start", "track_warm_beta"});
    s.tau_s = number_or(p, "tau_s", s.tau_s, "solver");
    s.gamma = number_or(p, "gamma", s.gamma, "solver");
    s.margin_m = number_or(p, "margin_m", s.margin_m, "solver");
    // The solver refuses (invalid_input on every call) what these ranges leave out.
    if (!(s.tau_s > 0 && s.tau_s <= kMaxTauS)) fail(p["tau_s"], "solver.tau_s", "must be > 0 and at most 10000 s");
    if (!(s.gamma > 0 && s.gamma <= 1000)) fail(p["gamma"], "solver.gamma", "must be > 0 and at most 1000");
    if (!(s.margin_m >= 0 && s.margin_m <= 1)) fail(p["margin_m"], "solver.margin_m", "must be in [0, 1] m");
    if (p["track_iterations"]) s.track_iterations = integer(p["track_iterations"], "solver.track_iterations", 1, kMaxTrackIterations);
    if (p["track_fallback_iterations"]) {
      s.track_fallback_iterations = integer(p["track_fallback_iterations"], "solver.track_fallback_iterations", 0,
                                            kMaxTrackFallbackIterations);
    }
    if (YAML::Node w = p["track_warm_start"]) {
      const std::string v = text(w, "solver.track_warm_start");
      if (v == "off") s.track_warm_start = 0;
      else if (v == "always") s.track_warm_start = 1;
      else if (v == "after_miss") s.track_warm_start = 2;
      else fail(w, "solver.track_warm_start", "must be off, always or after_miss");
    }
    if (YAML::Node b = p["track_warm_beta"]) {
      s.track_warm_beta = number(b, "solver.track_warm_beta");
      if (!(s.track_warm_beta > 0.0 && s.track_warm_beta <= 1.0)) fail(b, "solver.track_warm_beta", "must be in (0, 1]");
    }
  }
  if (YAML::Node sw = root["sweep"]) s.sweep = sweep_spec(sw);
  const YAML::Node arms = need(root, "arms", "");
  if (!arms.IsSequence() || arms.size() == 0) fail(arms, "arms", "expected a non-empty list");
  // Arms, people and static obstacles share one namespace: the report's pairs and columns are
  // named "<arm>-<name>".
  std::set<std::string> names;
  auto unique = [&](const YAML::Node& n, const std::string& name, const std::string& field) {
    if (!names.insert(name).second) fail(n["name"], field + ".name", "duplicate name '" + name + "'");
  };
  for (std::size_t i = 0; i < arms.size(); ++i) {
    s.arms.push_back(arm(arms[i], "arms[" + std::to_string(i) + "]"));
    unique(arms[i], s.arms.back().name, "arms[" + std::to_string(i) + "]");
    // The report writes <arm>.csv next to these files.
    static const std::set<std::string> reserved = {"clearance", "humans", "static", "summary", "no_avoidance"};
    if (reserved.count(s.arms.back().name) != 0) {
      fail(arms[i]["name"], "arms[" + std::to_string(i) + "].name", "'" + s.arms.back().name + "' is reserved for a report file");
    }
  }
  if (YAML::Node humans = root["humans"]) {
    require_list(humans, "humans");
    for (std::size_t i = 0; i < humans.size(); ++i) {
      s.humans.push_back(human(humans[i], "humans[" + std::to_string(i) + "]"));
      unique(humans[i], s.humans.back().name, "humans[" + std::to_string(i) + "]");
    }
  }
  if (YAML::Node st = root["static"]) {
    check_map(st, "static", {"boxes", "cylinders", "bodies"});
    if (YAML::Node boxes = st["boxes"]) {
      require_list(boxes, "static.boxes");
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        const std::string f = "static.boxes[" + std::to_string(i) + "]";
        check_map(boxes[i], f, {"name", "pose", "half_extents"});
        BoxSpec b;
        b.name = identifier(need(boxes[i], "name", f), f + ".name");
        b.pose = pose(need(boxes[i], "pose", f), f + ".pose");
        const YAML::Node he = need(boxes[i], "half_extents", f);
        (void)numbers(he, f + ".half_extents", 3);
        for (std::size_t k = 0; k < 3; ++k) b.half_extents_m[static_cast<Eigen::Index>(k)] = size(he[k], f + ".half_extents[" + std::to_string(k) + "]");
        unique(boxes[i], b.name, f);
        s.boxes.push_back(b);
      }
    }
    if (YAML::Node cyl = st["cylinders"]) {
      require_list(cyl, "static.cylinders");
      for (std::size_t i = 0; i < cyl.size(); ++i) {
        const std::string f = "static.cylinders[" + std::to_string(i) + "]";
        check_map(cyl[i], f, {"name", "pose", "radius", "half_length"});
        CylinderSpec c;
        c.name = identifier(need(cyl[i], "name", f), f + ".name");
        c.pose = pose(need(cyl[i], "pose", f), f + ".pose");
        c.radius_m = size(need(cyl[i], "radius", f), f + ".radius");
        c.half_length_m = size(need(cyl[i], "half_length", f), f + ".half_length");
        unique(cyl[i], c.name, f);
        s.cylinders.push_back(c);
      }
    }
    if (YAML::Node bodies = st["bodies"]) {
      require_list(bodies, "static.bodies");
      for (std::size_t i = 0; i < bodies.size(); ++i) {
        const std::string f = "static.bodies[" + std::to_string(i) + "]";
        check_map(bodies[i], f, {"name", "model", "set", "pose", "ignore_arm_links_upto", "ignore_arms"});
        BodySpec b;
        b.name = identifier(need(bodies[i], "name", f), f + ".name");
        b.model = text(need(bodies[i], "model", f), f + ".model");
        b.set = text(need(bodies[i], "set", f), f + ".set");
        if (find_body_set(b.model, b.set) == nullptr) fail(bodies[i], f, "unknown body model/set '" + b.model + "/" + b.set + "'");
        if (bodies[i]["pose"]) b.pose = pose(bodies[i]["pose"], f + ".pose");
        if (bodies[i]["ignore_arm_links_upto"]) {
          b.ignore_arm_links_upto = integer(bodies[i]["ignore_arm_links_upto"], f + ".ignore_arm_links_upto", -1, 64);
        }
        if (YAML::Node ia = bodies[i]["ignore_arms"]) {
          if (!bodies[i]["ignore_arm_links_upto"]) fail(ia, f + ".ignore_arms", "needs ignore_arm_links_upto");
          if (!ia.IsSequence() || ia.size() == 0) fail(ia, f + ".ignore_arms", "expected a non-empty list of arm names");
          for (std::size_t k = 0; k < ia.size(); ++k) {
            const std::string af = f + ".ignore_arms[" + std::to_string(k) + "]";
            const std::string name = identifier(ia[k], af);
            bool known = false;
            for (const auto& a : s.arms) known = known || a.name == name;
            if (!known) fail(ia[k], af, "no arm named '" + name + "'");
            for (const auto& seen : b.ignore_arms) {
              if (seen == name) fail(ia[k], af, "'" + name + "' given twice");
            }
            b.ignore_arms.push_back(name);
          }
        }
        unique(bodies[i], b.name, f);
        s.bodies.push_back(b);
      }
    }
  }
  return s;
}

}  // namespace

Eigen::Isometry3d PoseSpec::isometry() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = xyz;
  return X;
}

std::optional<Scenario> load_scenario(const std::string& path, std::string& error) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    error = path + ": is a directory, not a scenario file";
    return std::nullopt;
  }
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return scenario(root);
  } catch (const LoadError& e) {
    error = path + ":" + std::to_string(e.line) + ": " + e.field + ": " + e.what();
  } catch (const YAML::BadFile&) {
    error = path + ": cannot read the file";
  } catch (const YAML::ParserException& e) {
    error = path + ":" + std::to_string(e.mark.line + 1) + ": yaml: " + e.msg;
  } catch (const YAML::Exception& e) {
    error = path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg;
  } catch (const std::exception& e) {
    // yaml-cpp reads through a stream, which can throw (a FIFO closed early, an I/O error).
    error = path + ": cannot read the file (" + e.what() + ")";
  }
  return std::nullopt;
}

}  // namespace cfik::cell
