// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// 07_paper_experiment: the paper's experiment with the inhand controller in
// the Simbody harness.
//
// Teaches: the three phases — 0) grasp the frozen object, 1) release it and
// stabilise (hold the pose), 2) manipulate it (translate along y, rotate about
// x of the grasp's reference frame, hold, or waypoints) — driven by one
// HierarchicalController::step() per 1 ms cycle from sensed contacts and the
// object pose; and how to read the per-phase tracking metrics.
//
//   07_paper_experiment                       # the paper's default: cylinder, translate then rotate
//   07_paper_experiment --object box --task rotate --noise paper --out results/box
//   07_paper_experiment --help
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <sys/stat.h>

#include "inhand_sim/experiment.hpp"

namespace {

void usage(std::FILE* out) {
  std::fprintf(out,
      "usage: 07_paper_experiment [options]\n"
      "object:\n"
      "  --object NAME        sphere | cylinder | box | ellipsoid (default cylinder)\n"
      "  --radius R           sphere/cylinder radius [m] (default 0.025 / 0.014)\n"
      "  --height H           cylinder height [m] (default 0.09)\n"
      "  --box X,Y,Z          box edges [m] (default 0.06,0.04,0.21)\n"
      "  --semi-axes A,B,C    ellipsoid semi-axes [m] (default 0.020,0.025,0.035)\n"
      "  --mass M             [kg] (default 0.05)\n"
      "  --friction MS,MD     static, dynamic friction (default 1.0,0.8)\n"
      "  --mesh-edge E        mean face edge of meshed objects (cylinder, box) [m] (default 0.002)\n"
      "task:\n"
      "  --task NAME          translate | rotate | translate+rotate | hold | waypoints (default translate+rotate)\n"
      "  --amplitude A        translation along y [m] (default 0.005)\n"
      "  --angle A            rotation about x [rad] (default -0.2)\n"
      "  --move-time T        duration of each move [s] (default 1)\n"
      "  --waypoints LIST     'x,y,z,rx,ry,rz,T;...' offsets from the release pose in the reference frame\n"
      "                       [m, rad, s] (task waypoints)\n"
      "  --duration T         hold time of the hold task [s] (default 2)\n"
      "sensing:\n"
      "  --noise SPEC         none | paper (0.5 cm, 0.3 N) | SIGMA_POS,SIGMA_FORCE [m,N] (default none)\n"
      "  --dropout P,K        a contact is reported lost for K cycles with probability P per cycle\n"
      "  --tactile            contact points from a 34-taxel fingertip array\n"
      "  --seed N             noise seed (default 1)\n"
      "controller:\n"
      "  --kpp K --kpf K --kif K   composite controller gains (default 0.3, 0.02, 0.2)\n"
      "  --grip F             desired grip force per finger [N] (default 1)\n"
      "  --planner NAME       general | paper (default general)\n"
      "  --coupled            the coupled hand: one actuator per J1 + J2 (rigid split J1 = J2), IK in actuated\n"
      "                       coordinates\n"
      "  --period T           control period [s] (default 0.001)\n"
      "output:\n"
      "  --out DIR            write DIR/log.csv (every cycle) and DIR/summary.json (default: results)\n"
      "  --visualize          Simbody's visualizer (not built in this version: reported and ignored)\n"
      "  --help\n");
}

bool number(const char* text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(*value);
}

bool numbers(const std::string& text, std::vector<double>* out, std::size_t count) {
  out->clear();
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    double v = 0;
    if (!number(item.c_str(), &v)) return false;
    out->push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out->size() == count;
}

}  // namespace

int main(int argc, char** argv) {
  inhand_sim::ExperimentConfig config;
  std::string out_dir = "results";
  const auto fail = [](const std::string& message) {
    std::fprintf(stderr, "07_paper_experiment: %s (see --help)\n", message.c_str());
    return 2;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      usage(stdout);
      return 0;
    }
    if (arg == "--coupled") {
      config.coupled = true;
      continue;
    }
    if (arg == "--tactile") {
      config.noise.tactile_array = true;
      continue;
    }
    if (arg == "--visualize") {
      std::fprintf(stderr, "07_paper_experiment: --visualize is not available in this version; running without it\n");
      continue;
    }
    if (i + 1 >= argc) return fail("unknown option or missing value: " + arg);
    const std::string value = argv[++i];
    std::vector<double> v;
    double x = 0;
    const bool is_number = number(value.c_str(), &x);
    const auto positive = [&](double* target) {
      if (!is_number || !(x > 0)) return false;
      *target = x;
      return true;
    };
    if (arg == "--object") {
      if (value == "sphere") config.sim.object.shape = inhand_sim::ObjectShape::kSphere;
      else if (value == "cylinder") config.sim.object.shape = inhand_sim::ObjectShape::kCylinder;
      else if (value == "box") config.sim.object.shape = inhand_sim::ObjectShape::kBox;
      else if (value == "ellipsoid") config.sim.object.shape = inhand_sim::ObjectShape::kEllipsoid;
      else return fail("unknown object '" + value + "'");
    } else if (arg == "--radius") {
      if (!positive(&config.sim.object.radius)) return fail("--radius needs a positive number");
    } else if (arg == "--height") {
      if (!positive(&config.sim.object.height)) return fail("--height needs a positive number");
    } else if (arg == "--mesh-edge") {
      if (!positive(&config.sim.object.mesh_edge) || x < 2e-4) return fail("--mesh-edge needs a number >= 0.0002 m");
    } else if (arg == "--mass") {
      if (!positive(&config.sim.object.mass)) return fail("--mass needs a positive number");
    } else if (arg == "--box" || arg == "--semi-axes") {
      if (!numbers(value, &v, 3) || std::min(v[0], std::min(v[1], v[2])) <= 0)
        return fail(arg + " needs three positive numbers X,Y,Z");
      (arg == "--box" ? config.sim.object.box_size : config.sim.object.semi_axes) = Eigen::Vector3d(v[0], v[1], v[2]);
    } else if (arg == "--friction") {
      if (!numbers(value, &v, 2) || !(v[1] > 0) || v[1] > v[0]) return fail("--friction needs MS,MD with 0 < MD <= MS");
      config.sim.contact.static_friction = v[0];
      config.sim.contact.dynamic_friction = v[1];
    } else if (arg == "--task") {
      if (value == "translate") config.task = inhand_sim::Task::kTranslate;
      else if (value == "rotate") config.task = inhand_sim::Task::kRotate;
      else if (value == "translate+rotate") config.task = inhand_sim::Task::kTranslateAndRotate;
      else if (value == "hold") config.task = inhand_sim::Task::kHold;
      else if (value == "waypoints") config.task = inhand_sim::Task::kWaypoints;
      else return fail("unknown task '" + value + "'");
    } else if (arg == "--amplitude") {
      if (!is_number || std::abs(x) > 0.03) return fail("--amplitude needs a number within +-0.03 m");
      config.translation = x;
    } else if (arg == "--angle") {
      if (!is_number || std::abs(x) > 0.6) return fail("--angle needs a number within +-0.6 rad");
      config.rotation = x;
    } else if (arg == "--move-time") {
      if (!positive(&config.move_time)) return fail("--move-time needs a positive number");
    } else if (arg == "--duration") {
      if (!positive(&config.hold_time)) return fail("--duration needs a positive number");
    } else if (arg == "--waypoints") {
      std::size_t start = 0;
      config.waypoints.clear();
      while (start < value.size()) {
        const std::size_t semi = value.find(';', start);
        const std::string item = value.substr(start, semi == std::string::npos ? std::string::npos : semi - start);
        if (!numbers(item, &v, 7) || !(v[6] > 0)) return fail("--waypoints: each item needs x,y,z,rx,ry,rz,T with T > 0");
        inhand_sim::Waypoint w;
        w.translation = Eigen::Vector3d(v[0], v[1], v[2]);
        w.rotation = Eigen::Vector3d(v[3], v[4], v[5]);
        w.duration = v[6];
        config.waypoints.push_back(w);
        if (semi == std::string::npos) break;
        start = semi + 1;
      }
      if (config.waypoints.empty() || config.waypoints.size() > 15) return fail("--waypoints needs 1 to 15 items");
    } else if (arg == "--noise") {
      if (value == "none") {
        config.noise.position_sigma = config.noise.force_sigma = 0;
      } else if (value == "paper") {
        const auto paper = inhand_sim::NoiseParams::paper();
        config.noise.position_sigma = paper.position_sigma;
        config.noise.force_sigma = paper.force_sigma;
      } else if (numbers(value, &v, 2) && v[0] >= 0 && v[1] >= 0) {
        config.noise.position_sigma = v[0];
        config.noise.force_sigma = v[1];
      } else {
        return fail("--noise needs none, paper or SIGMA_POS,SIGMA_FORCE");
      }
    } else if (arg == "--dropout") {
      if (!numbers(value, &v, 2) || v[0] < 0 || v[0] > 1 || v[1] < 1) return fail("--dropout needs P,K with 0 <= P <= 1, K >= 1");
      config.noise.dropout_probability = v[0];
      config.noise.dropout_cycles = int(v[1]);
    } else if (arg == "--seed") {
      if (!is_number || x < 0) return fail("--seed needs a non-negative integer");
      config.noise.seed = std::uint64_t(x);
    } else if (arg == "--kpp" || arg == "--kpf" || arg == "--kif") {
      if (!is_number || x < 0) return fail(arg + " needs a non-negative number");
      (arg == "--kpp" ? config.kPp : arg == "--kpf" ? config.kPf : config.kIf) = x;
    } else if (arg == "--grip") {
      if (!positive(&config.grasp.grip_force)) return fail("--grip needs a positive number");
    } else if (arg == "--planner") {
      if (value != "paper" && value != "general") return fail("--planner needs paper or general");
      config.paper_planner = value == "paper";
    } else if (arg == "--period") {
      if (!is_number || !(x >= 1e-4 && x <= 0.02)) return fail("--period needs a number in [0.0001, 0.02] s");
      config.period = x;
    } else if (arg == "--out") {
      out_dir = value;
    } else {
      return fail("unknown option " + arg);
    }
  }
  if (config.task == inhand_sim::Task::kWaypoints && config.waypoints.empty())
    return fail("--task waypoints needs --waypoints");
  // Output folder (one level is created; its parent must exist).
  struct stat st {};
  if (stat(out_dir.c_str(), &st) != 0 && mkdir(out_dir.c_str(), 0755) != 0) return fail("cannot create " + out_dir);
  config.csv_path = out_dir + "/log.csv";

  const auto model = inhand::shadowHand<double>();
  std::printf("inhand: the paper's experiment — %s, %.0f g, task %s, noise %.1f mm / %.2f N%s, planner %s\n",
              inhand_sim::toString(config.sim.object.shape), 1e3 * config.sim.object.mass, inhand_sim::toString(config.task),
              1e3 * config.noise.position_sigma, config.noise.force_sigma, config.noise.tactile_array ? ", tactile array" : "",
              config.paper_planner ? "paper" : "general");
  if (config.coupled) std::printf("coupled hand: J0 = J1 + J2 per finger, rigid split J1 = J2, actuator targets\n");
  const auto r = inhand_sim::runExperiment(model, config);
  if (r.plan.ok)
    std::printf("grasp frame: y_r = (%.2f, %.2f, %.2f) in the palm frame (theta %.2f rad); gravity along -z_r; "
                "imbalance %.2f\n",
                r.plan.reference(0, 1), r.plan.reference(1, 1), r.plan.reference(2, 1),
                std::atan2(r.plan.reference(2, 1), r.plan.reference(1, 1)), r.plan.imbalance);
  if (r.grasp.contact_time > 0) {
    std::printf("phase 0 (frozen): contact at %.3f s; forces", r.grasp.contact_time);
    for (int f : r.plan.fingers)
      std::printf(" %s %.2f/%.2f N", model.fingers[std::size_t(f)].name.c_str(), r.grasp.force[std::size_t(f)],
                  r.grasp.force_target[std::size_t(f)]);
    std::printf("\n");
  }
  std::printf("\n%-10s %8s %10s %10s %12s %10s %10s %12s\n", "phase", "time[s]", "task rms", "task max", "off-axis max",
              "pos max", "angle max", "force rms[N]");
  for (const auto& p : r.phases) {
    const bool rotate = p.name == "rotate";
    double force = 0;
    int n = 0;
    for (double e : p.rms_force_error)
      if (e > 0) force += e * e, ++n;
    std::printf("%-10s %8.2f %7.3f %s %7.3f %s %9.3f mm %7.3f mm %7.4f rad %9.3f\n", p.name.c_str(), p.end - p.start,
                rotate ? p.rms_task : 1e3 * p.rms_task, rotate ? "rad" : " mm", rotate ? p.max_task : 1e3 * p.max_task,
                rotate ? "rad" : " mm", 1e3 * p.max_off_axis, 1e3 * p.max_position, p.max_angle,
                n ? std::sqrt(force / n) : 0.0);
  }
  std::printf("\n(translate: task = y_r error, off-axis = the rest of the position error; rotate: task = angle about\n"
              " x_r, angle max = the other angles; stabilise/hold: task = 0, angle = orientation error.)\n");
  std::printf("dropped: %s; real-time factor %.2f; %ld cycles logged\n",
              r.dropped ? ("yes, at t = " + std::to_string(r.drop_time) + " s").c_str() : "no", r.real_time_factor,
              r.cycles);
  {
    std::ofstream json(out_dir + "/summary.json");
    json << inhand_sim::toJson(config, r);
    if (!json) return fail("cannot write " + out_dir + "/summary.json");
  }
  std::printf("wrote %s/log.csv and %s/summary.json\n", out_dir.c_str(), out_dir.c_str());
  if (!r.ok) std::fprintf(stderr, "07_paper_experiment: %s\n", r.message.c_str());
  return r.ok ? 0 : 1;
}
