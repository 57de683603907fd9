// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/cli.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <set>
#include <sstream>
#include <string>

namespace inhand_sim {

namespace cli {

bool has(const std::vector<std::string>& args, const char* word) {
  return std::find(args.begin(), args.end(), word) != args.end();
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : sep) + i;
  return out;
}

std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string markdownCell(const std::string& text) {
  std::string out;
  for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

bool parseNumber(const std::string& text, bool integer, double* x) {
  if (text.empty() || text.find_first_not_of(integer ? "+-0123456789" : "+-0123456789.eE") != std::string::npos)
    return false;
  char* end = nullptr;
  *x = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(*x);
}

std::string parseInOrder(CLI::App& app, const std::vector<std::string>& args) {
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    const std::string what = e.what();
    return what.empty() ? std::string("bad command line") : what;
  } catch (const std::exception& e) {
    return std::string("bad command line: ") + e.what();
  }
  return {};
}

}  // namespace cli

namespace {

using cli::join;
using cli::num;

// --- The option table ---------------------------------------------------------

constexpr unsigned kAllShapes = 0xFu;  // one bit per ObjectShape
constexpr unsigned kAllTasks = 0x1Fu;  // one bit per Task
unsigned bit(ObjectShape s) { return 1u << unsigned(s); }
unsigned bit(Task t) { return 1u << unsigned(t); }

/// One number of an option's value, with the range a real rig has.
struct Field {
  std::string name;  ///< As in the value's syntax, e.g. "KP".
  double lo = 0, hi = 0;
  std::string unit;      ///< Empty: dimensionless.
  bool integer = false;  ///< Whole numbers only.
  /// The range is also the code's domain (kept with --allow-extreme). Else
  /// --allow-extreme keeps only the sign the range implies (lo > 0: > 0,
  /// lo >= 0: >= 0).
  bool hard = false;
};

using Groups = std::vector<std::vector<double>>;

/// A parsed value.
struct Value {
  std::string word;  ///< One of OptionSpec::words (or the text of a kText option).
  std::string name;  ///< NAME of NAME=NUMBERS (OptionSpec::named).
  Groups groups;     ///< The numbers: one group, or several (OptionSpec::list); none for a word.
  const std::vector<double>& numbers() const { return groups.front(); }
};

enum class Kind { kFlag, kWord, kNumbers, kText };

/// One option: what the parser, the help, the Markdown reference and
/// validate() know of it.
struct OptionSpec {
  std::string name, group, metavar, help;
  Kind kind = Kind::kNumbers;
  std::vector<std::string> words;   ///< Accepted words (kWord; alternatives to the numbers of kNumbers).
  std::vector<Field> fields;        ///< kNumbers: the numbers, in order.
  std::vector<std::size_t> counts;  ///< Accepted counts of numbers (empty: all the fields).
  bool optional_value = false;      ///< The value may be left out (--camera).
  bool list = false;                ///< ';'-separated groups of the fields (--waypoints).
  bool named = false;               ///< NAME=NUMBERS (--joint-limit).
  unsigned shapes = kAllShapes;     ///< Objects it applies to.
  unsigned tasks = kAllTasks;       ///< Tasks it applies to.
  std::string applies;              ///< Other condition, for the docs (see condition).
  /// Why it does not apply to a parsed config (empty: it does).
  std::function<std::string(const ExperimentOptions&)> condition;
  /// A check across the numbers of one group (empty: fine), e.g. MD <= MS.
  std::function<std::string(const std::vector<double>&)> relation;
  std::function<bool(const std::string&)> name_ok;  ///< named: NAME is valid.
  std::string name_text;                            ///< named: what NAME is.
  std::function<void(ExperimentOptions&, ParsedArgs&, const Value&)> apply;
  /// The values a config holds for it, to validate (empty: off, or nothing to check).
  std::function<Groups(const ExperimentOptions&)> current;
  /// Its default as text (from a default ExperimentOptions).
  std::function<std::string(const ExperimentOptions&)> show;
};

std::string whole(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", x);
  return b;
}

std::string joinGroups(const Groups& groups) {
  std::vector<std::string> gs;
  for (const auto& g : groups) {
    std::vector<std::string> items;
    for (double x : g) items.push_back(num(x));
    gs.push_back(join(items, ","));
  }
  return join(gs, ";");
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(sep, start);
    out.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return out;
    start = at + 1;
  }
}

std::string rangeText(const Field& f) {
  const std::string unit = f.unit.empty() ? "" : " " + f.unit;
  if (f.integer) return "{" + whole(f.lo) + ", ..., " + whole(f.hi) + "}" + unit;
  return "[" + num(f.lo) + ", " + num(f.hi) + "]" + unit;
}

std::string shapesText(unsigned shapes) {
  std::vector<std::string> names;
  for (auto s : {ObjectShape::kSphere, ObjectShape::kCylinder, ObjectShape::kBox, ObjectShape::kEllipsoid})
    if (shapes & bit(s)) names.push_back(toString(s));
  return join(names, ", ");
}

std::string tasksText(unsigned tasks) {
  std::vector<std::string> names;
  for (auto t : {Task::kTranslate, Task::kRotate, Task::kTranslateAndRotate, Task::kHold, Task::kWaypoints})
    if (tasks & bit(t)) names.push_back(toString(t));
  return join(names, ", ");
}

/// Empty, or what is wrong with @p x (written @p text) for @p f.
std::string checkNumber(const Field& f, double x, const std::string& text, OptionBounds bounds) {
  const std::string is = f.name + " = " + text;
  if (!std::isfinite(x)) return is + " is not a finite number";
  if (f.integer && x != std::floor(x)) return is + " is not an integer (" + f.name + " in " + rangeText(f) + ")";
  if (bounds == OptionBounds::kRig || f.hard) {
    if (!(x >= f.lo && x <= f.hi)) return is + " is outside " + rangeText(f);
  } else if ((f.lo > 0 && !(x > 0)) || (f.lo >= 0 && !(x >= 0))) {
    return is + " needs to be " + (f.lo > 0 ? "> 0" : ">= 0");
  }
  return {};
}

/// Empty, or what is wrong with @p text as a value of @p spec (*out: the value).
std::string parseValue(const OptionSpec& spec, const std::string& text, OptionBounds bounds, Value* out) {
  *out = Value{};
  if (spec.optional_value && text.empty()) return {};
  if (std::find(spec.words.begin(), spec.words.end(), text) != spec.words.end() || spec.kind == Kind::kText) {
    if (text.empty()) return "needs " + spec.metavar;
    out->word = text;
    return {};
  }
  if (spec.kind == Kind::kWord) return "'" + text + "' is not one of " + join(spec.words, ", ");
  std::string rest = text;
  if (spec.named) {
    const std::size_t eq = text.find('=');
    out->name = eq == std::string::npos ? std::string() : text.substr(0, eq);
    if (eq == std::string::npos || !spec.name_ok(out->name))
      return "'" + text + "' needs " + spec.metavar + " with " + spec.name_text;
    rest = text.substr(eq + 1);
  }
  std::vector<std::string> groups = spec.list ? split(rest, ';') : std::vector<std::string>{rest};
  if (spec.list && groups.size() > 1 && groups.back().empty()) groups.pop_back();  // a trailing ';'
  if (spec.list && groups.size() > kMaxWaypoints)
    return "'" + text + "' has " + std::to_string(groups.size()) + " items, at most " + std::to_string(kMaxWaypoints);
  std::vector<std::size_t> counts = spec.counts;
  if (counts.empty()) counts.push_back(spec.fields.size());
  for (const std::string& g : groups) {
    const std::vector<std::string> items = split(g, ',');
    if (std::find(counts.begin(), counts.end(), items.size()) == counts.end()) {
      std::string alternatives = spec.words.empty() ? "" : join(spec.words, ", ") + " or ";
      return "'" + g + "' needs " + alternatives + spec.metavar;
    }
    std::vector<double> numbers;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Field& f = spec.fields[i];
      double x = 0;
      if (!cli::parseNumber(items[i], f.integer, &x))
        return "'" + items[i] + "' is not " + (f.integer ? "an integer" : "a finite number") + " (" + f.name + " in " +
               rangeText(f) + ")";
      const std::string error = checkNumber(f, x, items[i], bounds);
      if (!error.empty()) return error;
      numbers.push_back(x);
    }
    if (spec.relation) {
      const std::string error = spec.relation(numbers);
      if (!error.empty()) return "'" + g + "': " + error;
    }
    out->groups.push_back(numbers);
  }
  return {};
}

// Builders of the table's rows.
using Apply = std::function<void(ExperimentOptions&, const Value&)>;
using Current = std::function<Groups(const ExperimentOptions&)>;

/// The fields every option has; the builders below add their kind's.
OptionSpec specOf(const char* name, const char* group, const char* metavar, const char* help, Kind kind) {
  OptionSpec s;
  s.name = name;
  s.group = group;
  s.metavar = metavar;
  s.help = help;
  s.kind = kind;
  return s;
}

OptionSpec flagOption(const char* name, const char* group, const char* help,
                      std::function<void(ExperimentOptions&)> apply, std::function<bool(const ExperimentOptions&)> on) {
  OptionSpec s = specOf(name, group, "", help, Kind::kFlag);
  s.apply = [apply](ExperimentOptions& c, ParsedArgs&, const Value&) { apply(c); };
  s.show = [on](const ExperimentOptions& c) { return std::string(on(c) ? "on" : "off"); };
  return s;
}

OptionSpec wordOption(const char* name, const char* group, const char* metavar, const char* help,
                      std::vector<std::string> words, Apply apply,
                      std::function<std::string(const ExperimentOptions&)> show) {
  OptionSpec s = specOf(name, group, metavar, help, Kind::kWord);
  s.words = std::move(words);
  s.apply = [apply](ExperimentOptions& c, ParsedArgs&, const Value& v) { apply(c, v); };
  s.show = std::move(show);
  return s;
}

/// An option whose value is any non-empty text (a path, a name checked by
/// its condition).
OptionSpec textOption(const char* name, const char* group, const char* metavar, const char* help,
                      std::function<void(ExperimentOptions&, ParsedArgs&, const Value&)> apply,
                      std::function<std::string(const ExperimentOptions&)> show) {
  OptionSpec s = specOf(name, group, metavar, help, Kind::kText);
  s.apply = std::move(apply);
  s.show = std::move(show);
  return s;
}

OptionSpec numberOption(const char* name, const char* group, const char* metavar, const char* help,
                        std::vector<Field> fields, Apply apply, Current current) {
  OptionSpec s = specOf(name, group, metavar, help, Kind::kNumbers);
  s.fields = std::move(fields);
  s.apply = [apply](ExperimentOptions& c, ParsedArgs&, const Value& v) { apply(c, v); };
  s.current = current;
  s.show = [current](const ExperimentOptions& c) {
    const Groups g = current(c);
    return g.empty() ? std::string("off") : joinGroups(g);
  };
  return s;
}

Eigen::Vector3d vec3(const std::vector<double>& v, std::size_t first = 0) {
  return Eigen::Vector3d(v[first], v[first + 1], v[first + 2]);
}

std::vector<double> list(const Eigen::Vector3d& a) { return {a.x(), a.y(), a.z()}; }

const char* kObject = "object";
const char* kTask = "task";
const char* kSensing = "sensing";
const char* kController = "controller";
const char* kFaults = "faults";
const char* kOutput = "output";

/// A phase-2 time of a fault [s] (faults start at most 10 min into phase 2).
Field faultTime() { return {"T", 0, 600, "s"}; }

std::vector<OptionSpec> buildTable() {
  std::vector<OptionSpec> t;
  using C = ExperimentOptions;
  using V = Value;
  // object
  t.push_back(wordOption(
      "--object", kObject, "NAME", "the object", {"sphere", "cylinder", "box", "ellipsoid"},
      [](C& c, const V& v) {
        const ObjectShape shapes[] = {ObjectShape::kSphere, ObjectShape::kCylinder, ObjectShape::kBox,
                                      ObjectShape::kEllipsoid};
        for (ObjectShape s : shapes)
          if (v.word == toString(s)) c.sim.object.shape = s;
      },
      [](const C& c) { return std::string(toString(c.sim.object.shape)); }));
  t.push_back(numberOption(
      "--radius", kObject, "R", "sphere or cylinder radius", {{"R", 0.005, 0.06, "m"}},
      [](C& c, const V& v) { c.sim.object.radius = v.numbers()[0]; },
      [](const C& c) { return c.sim.object.radius < 0 ? Groups{} : Groups{{c.sim.object.radius}}; }));
  t.back().shapes = bit(ObjectShape::kSphere) | bit(ObjectShape::kCylinder);
  t.back().show = [](const C& c) {
    ObjectOptions sphere = c.sim.object, cylinder = c.sim.object;
    sphere.shape = ObjectShape::kSphere;
    cylinder.shape = ObjectShape::kCylinder;
    return num(sphere.effectiveRadius()) + " (sphere), " + num(cylinder.effectiveRadius()) + " (cylinder)";
  };
  t.push_back(numberOption(
      "--height", kObject, "H", "cylinder height", {{"H", 0.01, 0.3, "m"}},
      [](C& c, const V& v) { c.sim.object.height = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.sim.object.height}}; }));
  t.back().shapes = bit(ObjectShape::kCylinder);
  t.push_back(numberOption(
      "--box", kObject, "X,Y,Z", "box edges", {{"X", 0.01, 0.3, "m"}, {"Y", 0.01, 0.3, "m"}, {"Z", 0.01, 0.3, "m"}},
      [](C& c, const V& v) { c.sim.object.box_size = vec3(v.numbers()); },
      [](const C& c) { return Groups{list(c.sim.object.box_size)}; }));
  t.back().shapes = bit(ObjectShape::kBox);
  t.push_back(numberOption(
      "--semi-axes", kObject, "A,B,C", "ellipsoid semi-axes",
      {{"A", 0.005, 0.15, "m"}, {"B", 0.005, 0.15, "m"}, {"C", 0.005, 0.15, "m"}},
      [](C& c, const V& v) { c.sim.object.semi_axes = vec3(v.numbers()); },
      [](const C& c) { return Groups{list(c.sim.object.semi_axes)}; }));
  t.back().shapes = bit(ObjectShape::kEllipsoid);
  t.push_back(numberOption(
      "--mass", kObject, "M", "object mass", {{"M", 0.001, 2, "kg"}},
      [](C& c, const V& v) { c.sim.object.mass = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.sim.object.mass}}; }));
  t.push_back(numberOption(
      "--friction", kObject, "MS,MD", "static and dynamic friction coefficients, MD <= MS",
      {{"MS", 0.05, 3, ""}, {"MD", 0.05, 3, ""}},
      [](C& c, const V& v) {
        c.sim.contact.static_friction = v.numbers()[0];
        c.sim.contact.dynamic_friction = v.numbers()[1];
      },
      [](const C& c) {
        return Groups{{c.sim.contact.static_friction, c.sim.contact.dynamic_friction}};
      }));
  t.back().relation = [](const std::vector<double>& v) { return v[1] <= v[0] ? std::string() : "needs MD <= MS"; };
  t.push_back(numberOption(
      "--mesh-edge", kObject, "E", "mean face edge of the meshed objects", {{"E", 2e-4, 0.01, "m", false, true}},
      [](C& c, const V& v) { c.sim.object.mesh_edge = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.sim.object.mesh_edge}}; }));
  t.back().shapes = bit(ObjectShape::kCylinder) | bit(ObjectShape::kBox);
  t.push_back(numberOption(
      "--soft-finger", kObject, "S",
      "fingertip torsional friction, S times a Hertz patch's (0: point contacts; the exact shapes, sphere and "
      "ellipsoid, get it, the meshed ones resist the spin by their elastic foundation)",
      {{"S", 0, 10, "", false, true}}, [](C& c, const V& v) { c.sim.contact.soft_finger = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.sim.contact.soft_finger}}; }));
  t.push_back(numberOption(
      "--slip-velocity", kObject, "V",
      "friction's transition velocity: below it friction is smoothed and objects creep",
      {{"V", 1e-6, 0.1, "m/s", false, true}},
      [](C& c, const V& v) { c.sim.contact.transition_velocity = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.sim.contact.transition_velocity}}; }));
  t.push_back(numberOption(
      "--frozen-slip-velocity", kObject, "V",
      "the transition velocity while the object is frozen for the grasp (Simbody; 0: --slip-velocity's)",
      {{"V", 0, 0.1, "m/s", false, true}},
      [](C& c, const V& v) { c.sim.contact.frozen_transition_velocity = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.sim.contact.frozen_transition_velocity}}; }));
  // task
  t.push_back(wordOption(
      "--task", kTask, "NAME", "phase 2's task", {"translate", "rotate", "translate+rotate", "hold", "waypoints"},
      [](C& c, const V& v) {
        for (Task k : {Task::kTranslate, Task::kRotate, Task::kTranslateAndRotate, Task::kHold, Task::kWaypoints})
          if (v.word == toString(k)) c.task.kind = k;
      },
      [](const C& c) { return std::string(toString(c.task.kind)); }));
  t.push_back(numberOption(
      "--amplitude", kTask, "A", "translation along y_r", {{"A", -0.03, 0.03, "m", false, true}},
      [](C& c, const V& v) { c.task.translation = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.task.translation}}; }));
  t.back().tasks = bit(Task::kTranslate) | bit(Task::kTranslateAndRotate);
  t.push_back(numberOption(
      "--angle", kTask, "A", "rotation about x_r", {{"A", -0.6, 0.6, "rad", false, true}},
      [](C& c, const V& v) { c.task.rotation = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.task.rotation}}; }));
  t.back().tasks = bit(Task::kRotate) | bit(Task::kTranslateAndRotate);
  t.push_back(numberOption(
      "--move-time", kTask, "T", "duration of each move", {{"T", 0.05, 60, "s"}},
      [](C& c, const V& v) { c.task.move_time = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.task.move_time}}; }));
  t.back().tasks = bit(Task::kTranslate) | bit(Task::kRotate) | bit(Task::kTranslateAndRotate);
  t.push_back(numberOption(
      "--waypoints", kTask, "'x,y,z,rx,ry,rz,T;...'",
      "offsets from the release pose in the reference frame, each reached in T",
      {{"x", -0.03, 0.03, "m"},
       {"y", -0.03, 0.03, "m"},
       {"z", -0.03, 0.03, "m"},
       {"rx", -0.6, 0.6, "rad"},
       {"ry", -0.6, 0.6, "rad"},
       {"rz", -0.6, 0.6, "rad"},
       {"T", 0.05, 60, "s"}},
      [](C& c, const V& v) {
        c.task.waypoints.clear();
        for (const auto& g : v.groups) {
          Waypoint w;
          w.translation = vec3(g);
          w.rotation = vec3(g, 3);
          w.duration = g[6];
          c.task.waypoints.push_back(w);
        }
      },
      [](const C& c) {
        Groups g;
        for (const Waypoint& w : c.task.waypoints) {
          std::vector<double> v = list(w.translation);
          for (double r : list(w.rotation)) v.push_back(r);
          v.push_back(w.duration);
          g.push_back(v);
        }
        return g;
      }));
  t.back().list = true;
  t.back().tasks = bit(Task::kWaypoints);
  t.back().show = [](const C&) { return std::string("none"); };
  t.push_back(numberOption(
      "--duration", kTask, "T", "hold time of the hold task", {{"T", 0.01, 600, "s"}},
      [](C& c, const V& v) { c.task.hold_time = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.task.hold_time}}; }));
  t.back().tasks = bit(Task::kHold);
  // sensing
  t.push_back(numberOption(
      "--noise", kSensing, "SP,SF",
      "contact sensing noise: Gaussian sigma on each contact point coordinate and on the normal force; none, or "
      "paper (0.005,0.3)",
      {{"SP", 0, 0.02, "m"}, {"SF", 0, 2, "N"}},
      [](C& c, const V& v) {
        NoiseOptions n;
        if (v.word == "paper") n = NoiseOptions::paper();
        if (v.word.empty()) {
          n.position_sigma = v.numbers()[0];
          n.force_sigma = v.numbers()[1];
        }
        c.sensing.noise.position_sigma = n.position_sigma;
        c.sensing.noise.force_sigma = n.force_sigma;
      },
      [](const C& c) {
        return Groups{{c.sensing.noise.position_sigma, c.sensing.noise.force_sigma}};
      }));
  t.back().words = {"none", "paper"};
  t.back().show = [](const C& c) {
    const auto& n = c.sensing.noise;
    return n.position_sigma == 0 && n.force_sigma == 0 ? std::string("none")
                                                       : num(n.position_sigma) + "," + num(n.force_sigma);
  };
  t.push_back(numberOption(
      "--dropout", kSensing, "P,K", "a contact is reported lost for K cycles with probability P per cycle",
      {{"P", 0, 1, "", false, true}, {"K", 1, 1000, "cycles", true}},
      [](C& c, const V& v) {
        c.sensing.noise.dropout_probability = v.numbers()[0];
        c.sensing.noise.dropout_cycles = int(v.numbers()[1]);
      },
      [](const C& c) {
        return Groups{{c.sensing.noise.dropout_probability, double(c.sensing.noise.dropout_cycles)}};
      }));
  t.push_back(flagOption(
      "--tactile", kSensing, "contact points from a 34-taxel fingertip array",
      [](C& c) { c.sensing.noise.tactile_array = true; }, [](const C& c) { return c.sensing.noise.tactile_array; }));
  t.push_back(numberOption(
      "--seed", kSensing, "N", "noise seed, of the contacts and the camera",
      {{"N", 0, 9007199254740992.0, "", true, true}},
      [](C& c, const V& v) { c.sensing.noise.seed = c.sensing.camera.seed = std::uint64_t(v.numbers()[0]); },
      [](const C& c) {
        return Groups{{double(c.sensing.noise.seed)}, {double(c.sensing.camera.seed)}};
      }));
  t.back().show = [](const C& c) { return std::to_string(c.sensing.noise.seed); };
  t.push_back(numberOption(
      "--camera", kSensing, "[RATE,LATENCY]",
      "the object pose from a camera: frames at RATE, each delivered LATENCY after its capture and held until the "
      "next (the value may be left out); off, the exact pose every cycle",
      {{"RATE", 1, 1000, "Hz"}, {"LATENCY", 0, 1, "s"}},
      [](C& c, const V& v) {
        c.sensing.camera.enabled = true;
        if (v.groups.empty()) return;
        c.sensing.camera.rate = v.numbers()[0];
        c.sensing.camera.latency = v.numbers()[1];
      },
      [](const C& c) {
        return c.sensing.camera.enabled ? Groups{{c.sensing.camera.rate, c.sensing.camera.latency}} : Groups{};
      }));
  t.back().optional_value = true;
  t.back().show = [](const C& c) {
    return "off; " + num(c.sensing.camera.rate) + "," + num(c.sensing.camera.latency) + " without a value";
  };
  t.push_back(numberOption(
      "--camera-noise", kSensing, "SP,SR",
      "camera noise: Gaussian sigma per position axis and per rotation-vector component (implies --camera)",
      {{"SP", 0, 0.1, "m"}, {"SR", 0, 1, "rad"}},
      [](C& c, const V& v) {
        c.sensing.camera.enabled = true;
        c.sensing.camera.position_sigma = v.numbers()[0];
        c.sensing.camera.rotation_sigma = v.numbers()[1];
      },
      [](const C& c) {
        return c.sensing.camera.enabled ? Groups{{c.sensing.camera.position_sigma, c.sensing.camera.rotation_sigma}}
                                        : Groups{};
      }));
  t.back().show = [](const C& c) {
    return num(c.sensing.camera.position_sigma) + "," + num(c.sensing.camera.rotation_sigma);
  };
  t.push_back(numberOption(
      "--occlusion", kSensing, "P",
      "camera occlusion gaps of U(0.1, 0.5) s start at P per second of visibility (implies --camera)",
      {{"P", 0, 100, "1/s"}},
      [](C& c, const V& v) {
        c.sensing.camera.enabled = true;
        c.sensing.camera.occlusion_rate = v.numbers()[0];
      },
      [](const C& c) { return c.sensing.camera.enabled ? Groups{{c.sensing.camera.occlusion_rate}} : Groups{}; }));
  t.back().show = [](const C& c) { return num(c.sensing.camera.occlusion_rate); };
  t.push_back(flagOption(
      "--tactile-only", kSensing,
      "no object pose after the hand-over: the controller's estimator carries the first cycle's exact pose by the "
      "contacts' motion alone (the drift is summary.json's estimate block)",
      [](C& c) { c.sensing.tactile_only = true; }, [](const C& c) { return c.sensing.tactile_only; }));
  t.back().condition = [](const C& c) {
    return c.sensing.camera.enabled ? std::string("excludes the camera (--camera, --camera-noise, --occlusion)")
                                    : std::string();
  };
  // controller
  t.push_back(numberOption(
      "--estimator-gain", kController, "G",
      "object estimator: the share of a camera frame's correction taken at its stamp (1: the frame replaces the "
      "estimate)",
      {{"G", 0.001, 1, ""}}, [](C& c, const V& v) { c.controller.estimator_gain = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.controller.estimator_gain}}; }));
  t.back().applies = "--camera";
  t.back().condition = [](const C& c) {
    return c.sensing.camera.enabled && !c.sensing.tactile_only ? std::string() : std::string("needs --camera");
  };
  t.push_back(numberOption(
      "--estimator-smoothing", kController, "S",
      "object estimator: the share of each cycle's measured contact point (in its fingertip's frame) taken into "
      "the point the fingertip carries (1: as measured)",
      {{"S", 0.001, 1, ""}}, [](C& c, const V& v) { c.controller.estimator_smoothing = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.controller.estimator_smoothing}}; }));
  t.back().applies = "--camera or --tactile-only";
  t.back().condition = [](const C& c) {
    return c.sensing.camera.enabled || c.sensing.tactile_only ? std::string()
                                                              : std::string("needs --camera or --tactile-only");
  };
  t.push_back(numberOption(
      "--kpp", kController, "K", "composite controller position gain (1 follows the micro-step in one cycle)",
      {{"K", 0, 1, ""}}, [](C& c, const V& v) { c.controller.kPp = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.controller.kPp}}; }));
  t.push_back(numberOption(
      "--kpf", kController, "K", "composite controller force gain: contact speed per newton of force error",
      {{"K", 0, 1, "m/(s N)"}}, [](C& c, const V& v) { c.controller.kPf = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.controller.kPf}}; }));
  t.push_back(numberOption(
      "--kif", kController, "K", "composite controller force integral gain", {{"K", 0, 10, "m/(s^2 N)"}},
      [](C& c, const V& v) { c.controller.kIf = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.controller.kIf}}; }));
  t.push_back(numberOption(
      "--derivative-time", kController, "T",
      "the object correction's derivative time: the correction acts on the pose error plus T times its rate, "
      "so the servo targets carry kPp T/dt times the error beside its integral, a stiffness against it on top of "
      "the servos' (0: the paper's law)",
      {{"T", 0, 1, "s"}}, [](C& c, const V& v) { c.controller.motion.derivative_time = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.controller.motion.derivative_time}}; }));
  t.push_back(flagOption(
      "--feedforward", kController,
      "velocity feed-forward: the planned object motion moves the contacts at gain 1, kPp acts on "
      "the tracking error alone",
      [](C& c) { c.controller.velocity_feedforward = true; },
      [](const C& c) { return c.controller.velocity_feedforward; }));
  t.push_back(numberOption(
      "--max-speed", kController, "V,W",
      "object correction limits: pose error per cycle at most V*dt, W*dt (the fingers move kPp of it per cycle)",
      {{"V", 1e-4, 1, "m/s"}, {"W", 1e-3, 10, "rad/s"}},
      [](C& c, const V& v) {
        c.controller.motion.max_linear_speed = v.numbers()[0];
        c.controller.motion.max_angular_speed = v.numbers()[1];
      },
      [](const C& c) {
        return Groups{{c.controller.motion.max_linear_speed, c.controller.motion.max_angular_speed}};
      }));
  t.push_back(flagOption(
      "--paper-law", kController,
      "the paper's position law: kPp 0.3 of the step to the plan at t + dt, no feed-forward, "
      "--max-speed 0.05,1 (later options override it)",
      [](C& c) { usePaperLaw(c); }, [](const C&) { return false; }));
  t.push_back(numberOption(
      "--grip", kController, "F", "desired grip force per finger", {{"F", 0.05, 20, "N"}},
      [](C& c, const V& v) { c.grasp.options.grip_force = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.grasp.options.grip_force}}; }));
  t.push_back(wordOption(
      "--planner", kController, "NAME", "the force planner", {"general", "paper"},
      [](C& c, const V& v) { c.controller.paper_planner = v.word == "paper"; },
      [](const C& c) { return std::string(c.controller.paper_planner ? "paper" : "general"); }));
  const auto general = [](const C& c) {
    return c.controller.paper_planner ? std::string("applies to --planner general only") : std::string();
  };
  t.push_back(numberOption(
      "--balance-weight", kController, "W",
      "weight of the force balance against the desired forces (the library's default 1e4 balances almost exactly)",
      {{"W", 0.01, 1e6, ""}}, [](C& c, const V& v) { c.controller.balance_weight = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.controller.balance_weight}}; }));
  t.back().applies = "--planner general";
  t.back().condition = general;
  t.push_back(flagOption(
      "--balance-moment", kController, "balance the moment of the normal forces about the object too",
      [](C& c) { c.controller.balance_moment = true; }, [](const C& c) { return c.controller.balance_moment; }));
  t.back().applies = "--planner general";
  t.back().condition = general;
  t.push_back(numberOption(
      "--rigid-reject", kController, "S",
      "remove the share S of the force loop's rigid object motion (the least-squares twist of the force parts; 0: "
      "the paper)",
      {{"S", 0, 1, "", false, true}}, [](C& c, const V& v) { c.controller.force_rigid_rejection = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.controller.force_rigid_rejection}}; }));
  t.push_back(wordOption(
      "--grasp-on-pose", kController, "MODE",
      "a grasp for the object's measured pose before the fingers close: carry (the plan moved with the object), "
      "replan (a new plan for the object where it is) or off (the plan as it is)",
      {"off", "carry", "replan"},
      [](C& c, const V& v) {
        for (GraspOnPose g : {GraspOnPose::kOff, GraspOnPose::kCarry, GraspOnPose::kReplan})
          if (v.word == toString(g)) c.grasp.on_pose = g;
      },
      [](const C& c) { return std::string(toString(c.grasp.on_pose)); }));
  t.push_back(flagOption(
      "--task-grasp", kController,
      "plan the grasp with room for the task: the postures with the fingertips carried to the "
      "task's extremes count in the planner's joint margin",
      [](C& c) { c.grasp.task_aware = true; }, [](const C& c) { return c.grasp.task_aware; }));
  t.push_back(wordOption(
      "--thumb-midline", kController, "MODE",
      "keep the grasp's thumb on the fingers' midline (the hand's thumb shifts only where no grasp is found "
      "there): on, off, or auto (on with --tactile-only: the weight then leaves no moment about the grasp axis "
      "for the contacts to creep under unseen)",
      {"auto", "on", "off"},
      [](C& c, const V& v) {
        for (ThumbMidline m : {ThumbMidline::kAuto, ThumbMidline::kOn, ThumbMidline::kOff})
          if (v.word == toString(m)) c.grasp.thumb_midline = m;
      },
      [](const C& c) { return std::string(toString(c.grasp.thumb_midline)); }));
  t.push_back(wordOption(
      "--palm-room", kController, "MODE",
      "which of the object's poses the harness keeps 1 mm clear of the palm's face, moving the placed object "
      "back along palm -y: start (where the fingers close) or task (also every pose the task turns or moves it "
      "to)",
      {"start", "task"},
      [](C& c, const V& v) {
        for (PalmRoom p : {PalmRoom::kStart, PalmRoom::kTask})
          if (v.word == toString(p)) c.grasp.palm_room = p;
      },
      [](const C& c) { return std::string(toString(c.grasp.palm_room)); }));
  t.push_back(flagOption(
      "--cold-start", kController,
      "the controller starts from the measured angles, not the squeeze's targets (drops the grip's "
      "preload at the hand-over; for comparison)",
      [](C& c) { c.controller.cold_start = true; }, [](const C& c) { return c.controller.cold_start; }));
  t.push_back(numberOption(
      "--joint-limit", kController, "J=LO,HI",
      "change finger joint J's limits for this run (repeatable; e.g. THJ5=-1.0472,1.5 for a thumb with more range)",
      {{"LO", -3.1416, 3.1416, "rad"}, {"HI", -3.1416, 3.1416, "rad"}},
      [](C& c, const V& v) {
        c.hand.joint_limits.push_back({v.name, v.numbers()[0], v.numbers()[1]});
      },
      [](const C& c) {
        Groups g;
        for (const auto& l : c.hand.joint_limits) g.push_back({l.lower, l.upper});
        return g;
      }));
  t.back().named = true;
  // Any name here; condition checks it against the run's hand.
  t.back().name_ok = [](const std::string& name) { return !name.empty(); };
  t.back().name_text = "J a finger joint of the hand (e.g. THJ5)";
  t.back().condition = [](const C& c) {
    SimHand hand;
    std::string error;
    if (!findSimHand(c.hand.name, hand, error)) return std::string();  // (--hand reports it)
    for (const auto& l : c.hand.joint_limits)
      if (hand.model.fingerOfJoint(hand.model.jointIndex(l.joint)) < 0)
        return "the " + c.hand.name + " hand has no finger joint " + l.joint;
    return std::string();
  };
  t.back().relation = [](const std::vector<double>& v) { return v[0] < v[1] ? std::string() : "needs LO < HI"; };
  t.back().show = [](const C&) { return std::string("the model's"); };
  t.push_back(flagOption(
      "--uniform-squeeze", kController,
      "squeeze every finger to --grip and the thumb to their balance, and hold those (the paper; "
      "off: shares that also balance the contacts' moment)",
      [](C& c) { c.grasp.options.balance_moment = false; },
      [](const C& c) { return !c.grasp.options.balance_moment; }));
  t.push_back(numberOption(
      "--squeeze-ends", kController, "R",
      "the balanced squeeze: the two outer fingers along x_r start from (1 + R) of the grip, the ones between from "
      "less (same sum)",
      {{"R", 0, 1, "", false, true}}, [](C& c, const V& v) { c.grasp.options.end_share = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.grasp.options.end_share}}; }));
  t.back().applies = "the balanced squeeze (not --uniform-squeeze)";
  t.back().condition = [](const C& c) {
    return c.grasp.options.balance_moment ? std::string() : std::string("does not apply with --uniform-squeeze");
  };
  t.push_back(flagOption(
      "--grip-adapt", kController,
      "grip adaptation: raise the desired forces (up to 3x) while a contact slips (> 4 mm/s over "
      "the object) or the object is more than 2 mm off its target",
      [](C& c) { c.controller.grip_adaptation = true; }, [](const C& c) { return c.controller.grip_adaptation; }));
  t.push_back(numberOption(
      "--release-grip", kController, "S[,DELAY,RATE]",
      "a firm grip at the release: squeeze with S x --grip, then (no slip for DELAY) relax to --grip at RATE x per "
      "second; a slip raises it as --grip-adapt does (S 1: off)",
      {{"S", 1, 5, "", false, true}, {"DELAY", 0, 60, "s"}, {"RATE", 0.01, 100, "1/s"}},
      [](C& c, const V& v) {
        c.controller.release_scale = v.numbers()[0];
        if (v.numbers().size() == 3) {
          c.controller.relax_delay = v.numbers()[1];
          c.controller.relax_rate = v.numbers()[2];
        }
      },
      [](const C& c) {
        return Groups{{c.controller.release_scale, c.controller.relax_delay, c.controller.relax_rate}};
      }));
  t.back().counts = {1, 3};
  t.push_back(numberOption(
      "--max-finger-force", kController, "F",
      "a per-finger maximum of the grip: the squeeze and the grip adaptation never ask more of a finger than F "
      "(the squeeze's shares scaled down together; the controller's force targets bounded while its grip "
      "adaptation is on)",
      {{"F", 0.05, 20, "N"}}, [](C& c, const V& v) { c.controller.max_finger_force = v.numbers()[0]; },
      [](const C& c) {
        return std::isfinite(c.controller.max_finger_force) ? Groups{{c.controller.max_finger_force}} : Groups{};
      }));
  t.push_back(flagOption(
      "--relax-repeat", kController,
      "with --release-grip: relax again after each quiet DELAY (off: a slip once the grip falls "
      "ends the relaxation)",
      [](C& c) { c.controller.relax_once = false; }, [](const C& c) { return !c.controller.relax_once; }));
  t.push_back(flagOption(
      "--load-comp", kController,
      "load compensation: the planned forces push the object back toward its target (a PI law on "
      "its position error)",
      [](C& c) { c.controller.load.enabled = true; }, [](const C& c) { return c.controller.load.enabled; }));
  t.push_back(numberOption(
      "--load-gains", kController, "KP,KI,MAX", "load compensation's gains (implies --load-comp)",
      {{"KP", 0, 1e4, "N/m"}, {"KI", 0, 1e5, "N/(m s)"}, {"MAX", 0, 20, "N"}},
      [](C& c, const V& v) {
        c.controller.load.enabled = true;
        c.controller.load.stiffness = v.numbers()[0];
        c.controller.load.integral_gain = v.numbers()[1];
        c.controller.load.max_force = v.numbers()[2];
      },
      [](const C& c) {
        const auto& l = c.controller.load;
        return Groups{{l.stiffness, l.integral_gain, l.max_force}};
      }));
  t.push_back(flagOption(
      "--coupled", kController,
      "the coupled hand: one actuator per J1 + J2 (rigid split J1 = J2), IK in actuated coordinates",
      [](C& c) { c.hand.coupled = true; }, [](const C& c) { return c.hand.coupled; }));
  t.push_back(numberOption(
      "--period", kController, "T", "control period", {{"T", 1e-4, 0.02, "s", false, true}},
      [](C& c, const V& v) { c.controller.period = v.numbers()[0]; },
      [](const C& c) { return Groups{{c.controller.period}}; }));
  t.push_back(wordOption(
      "--engine", kController, "NAME",
      "the physics engine: simbody (the reference) or mujoco (the same rig generated as MJCF, faster)",
      {"simbody", "mujoco"},
      [](C& c, const V& v) { c.sim.engine = v.word == "mujoco" ? EngineKind::kMujoco : EngineKind::kSimbody; },
      [](const C& c) { return std::string(toString(c.sim.engine)); }));
  t.push_back(textOption(
      "--hand", kController, "NAME|FILE",
      "the hand: shadow (the Shadow Dexterous Hand, the paper's), allegro (the Allegro hand v3), three_finger "
      "(two fingers and a thumb, inhand::threeFingerHand()), or a hand description file (JSON) or the URDF "
      "X.urdf with its description X.hand.json beside it (docs/simulation.md, hand description files)",
      [](C& c, ParsedArgs&, const V& v) { c.hand.name = v.word; }, [](const C& c) { return c.hand.name; }));
  t.back().condition = [](const C& c) {
    SimHand hand;
    std::string error;
    return findSimHand(c.hand.name, hand, error) ? std::string() : error;
  };
  t.push_back(numberOption(
      "--servo", kController, "KP,KD", "the simulated hand's joint servos: stiffness and damping",
      {{"KP", 0.05, 50, "N m/rad"}, {"KD", 0, 1, "N m s/rad"}},
      [](C& c, const V& v) {
        c.sim.servo.kp = v.numbers()[0];
        c.sim.servo.kd = v.numbers()[1];
      },
      [](const C& c) {
        return Groups{{c.sim.servo.kp, c.sim.servo.kd}};
      }));
  // faults
  t.push_back(numberOption(
      "--offset", kFaults, "X,Y,Z,RX,RY,RZ",
      "object offset from the planned grasp pose, reference frame (one that puts the object within 1 mm of the "
      "palm's face, or into it, is moved back to 1 mm in front of it)",
      {{"X", -0.02, 0.02, "m", false, true},
       {"Y", -0.02, 0.02, "m", false, true},
       {"Z", -0.02, 0.02, "m", false, true},
       {"RX", -0.5, 0.5, "rad", false, true},
       {"RY", -0.5, 0.5, "rad", false, true},
       {"RZ", -0.5, 0.5, "rad", false, true}},
      [](C& c, const V& v) {
        c.grasp.object_offset.translation = vec3(v.numbers());
        c.grasp.object_offset.rotation = inhand::expSO3<double>(vec3(v.numbers(), 3));
      },
      [](const C& c) {
        std::vector<double> v = list(c.grasp.object_offset.translation);
        for (double r : list(inhand::logSO3<double>(c.grasp.object_offset.rotation))) v.push_back(r);
        return Groups{v};
      }));
  t.push_back(numberOption(
      "--stale", kFaults, "T,K",
      "at T (from the start of phase 2) the controller gets the same (stale, stamped) "
      "measurement for K cycles",
      {faultTime(), {"K", 1, 100000, "cycles", true}},
      [](C& c, const V& v) {
        c.faults.stale_start = v.numbers()[0];
        c.faults.stale_cycles = int(v.numbers()[1]);
      },
      [](const C& c) {
        return c.faults.stale_start >= 0 ? Groups{{c.faults.stale_start, double(c.faults.stale_cycles)}} : Groups{};
      }));
  t.push_back(numberOption(
      "--impulse", kFaults, "T,JX,JY,JZ",
      "at T (from the start of phase 2) an impulse on the object, reference frame (one cycle's force)",
      {faultTime(), {"JX", -0.1, 0.1, "N s"}, {"JY", -0.1, 0.1, "N s"}, {"JZ", -0.1, 0.1, "N s"}},
      [](C& c, const V& v) {
        c.faults.impulse_time = v.numbers()[0];
        c.faults.impulse = vec3(v.numbers(), 1);
      },
      [](const C& c) {
        const auto& f = c.faults;
        return f.impulse_time >= 0 ? Groups{{f.impulse_time, f.impulse.x(), f.impulse.y(), f.impulse.z()}} : Groups{};
      }));
  t.push_back(numberOption(
      "--add-mass", kFaults, "T,M",
      "at T (from the start of phase 2) the object's weight grows by that of M (inertia unchanged)",
      {faultTime(), {"M", 0, 2, "kg"}},
      [](C& c, const V& v) {
        c.faults.mass_change_time = v.numbers()[0];
        c.faults.added_mass = v.numbers()[1];
      },
      [](const C& c) {
        return c.faults.mass_change_time >= 0 ? Groups{{c.faults.mass_change_time, c.faults.added_mass}} : Groups{};
      }));
  t.push_back(numberOption(
      "--stuck", kFaults, "F,T,D",
      "finger F's servos (the hand's finger index; the Shadow's 0 FF .. 4 TH) keep their targets from T (from the "
      "start of phase 2) for D",
      {{"F", 0, 4, "", true, true}, faultTime(), {"D", 0.001, 600, "s"}},
      [](C& c, const V& v) {
        c.faults.stuck_finger = int(v.numbers()[0]);
        c.faults.stuck_start = v.numbers()[1];
        c.faults.stuck_duration = v.numbers()[2];
      },
      [](const C& c) {
        const auto& f = c.faults;
        return f.stuck_finger >= 0 ? Groups{{double(f.stuck_finger), f.stuck_start, f.stuck_duration}} : Groups{};
      }));
  t.back().condition = [](const C& c) {
    SimHand hand;
    std::string error;
    if (!findSimHand(c.hand.name, hand, error)) return std::string();  // (--hand reports it)
    const int n = hand.model.numFingers();
    return c.faults.stuck_finger < n ? std::string()
                                     : "F = " + std::to_string(c.faults.stuck_finger) + " is not a finger of the " +
                                           c.hand.name + " hand (0 .. " + std::to_string(n - 1) + ")";
  };
  t.push_back(flagOption(
      "--allow-extreme", kFaults,
      "accept values outside the rig ranges (anywhere on the line; values keep their form and sign): "
      "stress tests of the simulator, whose watchdog ends a run it cannot resolve",
      [](C&) {}, [](const C&) { return false; }));
  // output
  t.push_back(textOption(
      "--out", kOutput, "DIR",
      "write DIR/log.csv (every cycle) and DIR/summary.json (DIR and its missing parents are created)",
      [](C&, ParsedArgs& r, const V& v) { r.out_dir = v.word; }, [](const C&) { return ParsedArgs{}.out_dir; }));
  t.push_back(numberOption(
      "--geometry-every", kOutput, "K",
      "write DIR/geometry.csv (the hand's link frames, the object, the contacts) every K cycles and "
      "DIR/geometry.json, for scripts/render_run.py; 0: not",
      {{"K", 0, 10000, "cycles", true, true}}, [](C& c, const V& v) { c.geometry_every = int(v.numbers()[0]); },
      [](const C& c) { return Groups{{double(c.geometry_every)}}; }));
  t.push_back(textOption(
      "--from-summary", kOutput, "FILE",
      "replay the run a summary.json records: its command line first, then the other options given (they win); "
      "read by paper_experiment before the other options, so not inside a summary or a campaign's --demo-args",
      [](C&, ParsedArgs&, const V&) {}, [](const C&) { return std::string("off"); }));
  t.back().applies = "paper_experiment's own command line";
  t.back().condition = [](const C&) { return std::string("is read by paper_experiment itself, before the others"); };
  t.push_back(flagOption(
      "--visualize", kOutput,
      "show the run in Simbody's visualizer (needs a display; without one the run goes on without "
      "it and says so)",
      [](C& c) { c.sim.visualize = true; }, [](const C& c) { return c.sim.visualize; }));
  t.push_back(flagOption(
      "--help-markdown", kOutput, "print the options as Markdown (docs/options.md) and exit", [](C&) {},
      [](const C&) { return false; }));
  return t;
}

const std::vector<OptionSpec>& table() {
  static const std::vector<OptionSpec> t = buildTable();
  return t;
}

std::string unitsText(const OptionSpec& s) {
  std::vector<std::string> units;
  for (const Field& f : s.fields)
    if (!f.unit.empty() && std::find(units.begin(), units.end(), f.unit) == units.end()) units.push_back(f.unit);
  return join(units, ", ");
}

std::string rangesText(const OptionSpec& s) {
  if (s.kind == Kind::kWord) return join(s.words, ", ");
  std::vector<std::string> parts;
  for (const std::string& w : s.words) parts.push_back(w);
  for (const Field& f : s.fields) parts.push_back((s.fields.size() > 1 ? f.name + " " : "") + rangeText(f));
  if (!s.relation || s.fields.size() < 2) return join(parts, "; ");
  return join(parts, "; ") + (s.name == "--friction" ? "; MD <= MS" : "; LO < HI");
}

std::string appliesText(const OptionSpec& s) {
  std::vector<std::string> parts;
  if (s.shapes != kAllShapes) parts.push_back("--object " + shapesText(s.shapes));
  if (s.tasks != kAllTasks) parts.push_back("--task " + tasksText(s.tasks));
  if (!s.applies.empty()) parts.push_back(s.applies);
  return join(parts, "; ");
}

std::string description(const OptionSpec& s, const ExperimentOptions& defaults) {
  std::string d = s.help;
  if (s.kind == Kind::kWord) d += "; one of " + rangesText(s);
  if (s.kind == Kind::kNumbers) d += "; range " + rangesText(s);
  d += "; default " + s.show(defaults);
  const std::string applies = appliesText(s);
  if (!applies.empty()) d += "; only for " + applies;
  return d;
}

// --- The parser ---------------------------------------------------------------

struct ParseState {
  ExperimentOptions* config = nullptr;
  ParsedArgs* result = nullptr;
  OptionBounds bounds = OptionBounds::kRig;
  std::set<std::string> given;  ///< Options that were on the line.
};

/// Registers the table with @p app; the callbacks apply to @p state (in the
/// line's order: each runs as its option is parsed).
void registerOptions(CLI::App& app, ParseState& state) {
  static const ExperimentOptions defaults;
  app.description("paper_experiment: the paper's experiment with the inhand controller in the Simbody harness");
  app.footer(
      "Ranges are those of a real rig (docs/options.md); --allow-extreme lifts them. Options that do not apply to "
      "the object or task are refused.");
  app.get_formatter()->column_width(36);
  for (const OptionSpec& spec : table()) {
    CLI::Option* o = nullptr;
    const std::string desc = description(spec, defaults);
    if (spec.kind == Kind::kFlag) {
      o = app.add_flag_callback(
          spec.name,
          [&state, &spec] {
            state.given.insert(spec.name);
            spec.apply(*state.config, *state.result, Value{});
          },
          desc);
    } else {
      o = app.add_option(
          spec.name,
          [&state, &spec](const CLI::results_t& results) {
            Value v;
            const std::string text = results.empty() ? std::string() : results.front();
            const std::string error = parseValue(spec, text, state.bounds, &v);
            if (!error.empty()) throw CLI::ValidationError(spec.name, error);
            state.given.insert(spec.name);
            spec.apply(*state.config, *state.result, v);
            return true;
          },
          desc);
      o->type_name(spec.metavar);
      if (spec.optional_value)
        o->expected(0, 1);
      else
        o->expected(1);
      o->check(CLI::Validator(
          [&state, &spec](std::string& text) {
            Value v;
            return parseValue(spec, text, state.bounds, &v);
          },
          ""));
    }
    o->group(spec.group)->trigger_on_parse();
  }
  app.set_help_flag("-h,--help", "print this help and exit")->group(kOutput);
}

/// Empty, or why an option on the line does not apply to @p config.
std::string applicability(const ParseState& state) {
  const ExperimentOptions& c = *state.config;
  for (const OptionSpec& spec : table()) {
    if (!state.given.count(spec.name)) continue;
    if (!(spec.shapes & bit(c.sim.object.shape)))
      return spec.name + " does not apply to --object " + toString(c.sim.object.shape) + " (only to " +
             shapesText(spec.shapes) + ")";
    if (!(spec.tasks & bit(c.task.kind)))
      return spec.name + " does not apply to --task " + toString(c.task.kind) + " (only to " + tasksText(spec.tasks) +
             ")";
    if (spec.condition) {
      const std::string why = spec.condition(c);
      if (!why.empty()) return spec.name + " " + why;
    }
  }
  return {};
}

}  // namespace

void printExperimentUsage(std::FILE* out) {
  ExperimentOptions config;
  ParsedArgs result;
  ParseState state;
  state.config = &config;
  state.result = &result;
  CLI::App app;
  registerOptions(app, state);
  app.name("paper_experiment");
  std::fputs(app.help().c_str(), out);
}

ParsedArgs parseExperimentArgs(const std::vector<std::string>& args, ExperimentOptions& config) {
  ParsedArgs r;
  if (cli::has(args, "--help") || cli::has(args, "-h")) {
    r.help = true;
    return r;
  }
  if (cli::has(args, "--help-markdown")) {
    r.markdown = true;
    return r;
  }
  r.extreme = cli::has(args, "--allow-extreme");
  ParseState state;
  state.config = &config;
  state.result = &r;
  state.bounds = r.extreme ? OptionBounds::kDomain : OptionBounds::kRig;
  {
    CLI::App app;
    registerOptions(app, state);
    app.name("paper_experiment");
    r.error = cli::parseInOrder(app, args);
    if (!r.error.empty()) return r;
  }
  r.error = applicability(state);
  if (r.error.empty() && config.task.kind == Task::kWaypoints && config.task.waypoints.empty())
    r.error = "--task waypoints needs --waypoints";
  if (r.error.empty()) {
    const std::vector<std::string> problems = validate(config, state.bounds);
    if (!problems.empty()) r.error = problems.front();
  }
  r.ok = r.error.empty();
  return r;
}

std::vector<std::string> validate(const ExperimentOptions& config, OptionBounds bounds) {
  std::vector<std::string> problems;
  for (const OptionSpec& spec : table()) {
    if (!spec.current) continue;
    for (const std::vector<double>& g : spec.current(config)) {
      std::string error;
      for (std::size_t i = 0; i < g.size() && i < spec.fields.size() && error.empty(); ++i)
        error = checkNumber(spec.fields[i], g[i], num(g[i]), bounds);
      if (error.empty() && spec.relation) error = spec.relation(g);
      if (!error.empty()) problems.push_back(spec.name + ": " + error);
    }
    if (spec.named)
      for (const auto& l : config.hand.joint_limits)
        if (!spec.name_ok(l.joint)) problems.push_back(spec.name + ": '" + l.joint + "' is not a finger joint");
  }
  if (config.task.kind == Task::kWaypoints && config.task.waypoints.empty())
    problems.push_back("--waypoints: the waypoints task needs at least one waypoint");
  if (config.sensing.tactile_only && config.sensing.camera.enabled)
    problems.push_back("--tactile-only: excludes the camera (--camera)");
  if (config.task.waypoints.size() > kMaxWaypoints)
    problems.push_back("--waypoints: at most " + std::to_string(kMaxWaypoints) + " waypoints");
  return problems;
}

std::string experimentOptionsMarkdown() {
  static const ExperimentOptions defaults;
  const auto cell = cli::markdownCell;
  std::ostringstream md;
  md << "# paper_experiment's options\n\n"
     << "<!-- Generated by `build/apps/paper_experiment --help-markdown` from the option table in sim/src/cli.cpp; "
        "ctest app.options_doc_is_current fails when this file differs. Do not edit by hand. -->\n\n"
     << "The demo (`build/apps/paper_experiment`) and the campaign's trials (`build/apps/campaign`, whose trials are "
        "demo command lines) take these options. One table in `sim/src/cli.cpp` gives each option's value, unit, "
        "default (read from `ExperimentOptions`' defaults), range and the objects and tasks it applies to; the parser, "
        "`--help`, this page and `inhand_sim::validate()` (the same checks for an `ExperimentOptions` built in code) "
        "all come from it.\n\n"
     << "- A value outside its range, of the wrong form (a non-integer for an integer, `nan`, `inf`, a missing or "
        "extra number) or an option that does not apply to the chosen object or task (e.g. `--box` with `--object "
        "sphere`) is refused with a message naming the option, the value and the range; the programs exit 2.\n"
     << "- Options apply in their order: a later one overrides an earlier one (e.g. `--kpp` after `--paper-law`).\n"
     << "- The ranges are those of a real rig for a human-sized hand such as the Shadow hand: objects it can hold "
        "(1 g to 2 kg, sizes from 5 mm to 30 cm), friction coefficients of real materials (0.05, PTFE on steel, to 3, "
        "soft rubber), joint servos as stiff as finger-sized actuators get (at most 50 N m/rad, damping up to "
        "1 N m s/rad; the simulator's default is 2 and 0.03, the campaign's rated servo 8 and 0.06), contact sensing "
        "noise up to 4 times the paper's (2 cm, 2 N), grip forces up to 20 N per finger, disturbances a hand could "
        "meet (impulses up to 0.1 N s, added masses up to 2 kg). Ranges marked *hard* are also the code's domain.\n"
     << "- `--allow-extreme` lifts the rig ranges (not the *hard* ones, nor the form and sign of the values) for "
        "stress tests of the simulator: its watchdog ends a run that it cannot resolve (`docs/simulation.md`).\n";
  std::string group;
  for (const OptionSpec& s : table()) {
    if (s.group != group) {
      group = s.group;
      md << "\n## " << group << "\n\n"
         << "| Option | Value | Unit | Default | Range | Applies to | Meaning |\n"
         << "|---|---|---|---|---|---|---|\n";
    }
    std::string range = s.kind == Kind::kFlag || s.kind == Kind::kText ? "" : rangesText(s);
    bool hard = false;
    for (const Field& f : s.fields) hard = hard || f.hard;
    if (hard) range += " (*hard*" + std::string(s.fields.size() > 1 ? ": " : "");
    if (hard && s.fields.size() > 1) {
      std::vector<std::string> names;
      for (const Field& f : s.fields)
        if (f.hard) names.push_back(f.name);
      range += join(names, ", ");
    }
    if (hard) range += ")";
    const std::string applies = appliesText(s);
    md << "| `" << s.name << "` | " << (s.metavar.empty() ? "" : "`" + cell(s.metavar) + "`") << " | "
       << cell(unitsText(s)) << " | " << cell(s.show(defaults)) << " | " << cell(range) << " | "
       << cell(applies.empty() ? "all" : applies) << " | " << cell(s.help) << " |\n";
  }
  md << "| `-h`, `--help` |  |  |  |  | all | print the options and exit |\n";
  return md.str();
}

}  // namespace inhand_sim
