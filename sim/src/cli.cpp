// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/cli.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace inhand_sim {

namespace {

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

void printExperimentUsage(std::FILE* out) {
  std::fprintf(
      out,
      "usage: paper_experiment [options]\n"
      "object:\n"
      "  --object NAME        sphere | cylinder | box | ellipsoid (default cylinder)\n"
      "  --radius R           sphere/cylinder radius [m] (default 0.025 / 0.014)\n"
      "  --height H           cylinder height [m] (default 0.09)\n"
      "  --box X,Y,Z          box edges [m] (default 0.06,0.04,0.21)\n"
      "  --semi-axes A,B,C    ellipsoid semi-axes [m] (default 0.020,0.025,0.035)\n"
      "  --mass M             [kg] (default 0.05)\n"
      "  --friction MS,MD     static, dynamic friction (default 1.0,0.8)\n"
      "  --mesh-edge E        mean face edge of meshed objects (cylinder, box) [m] (default 0.002)\n"
      "  --soft-finger S      fingertip torsional friction, S times a Hertz patch's (default 0: point contacts)\n"
      "  --slip-velocity V    friction's transition velocity: below it friction is smoothed and objects creep [m/s] "
      "(default 0.001)\n"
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
      "  --seed N             noise seed, of the contacts and the camera (default 1)\n"
      "  --camera [RATE,LATENCY]  the object pose from a camera: frames at RATE [Hz], each delivered LATENCY\n"
      "                       [s] after its capture and held until the next (default off; 30,0.05 when no\n"
      "                       value is given); off, the exact pose every cycle\n"
      "  --camera-noise SP,SR camera noise: Gaussian sigma per position axis [m] and per rotation-vector\n"
      "                       component [rad] (default 0.001,0.02; implies --camera)\n"
      "  --occlusion P        camera occlusion gaps of U(0.1, 0.5) s start at P per second of visibility\n"
      "                       (default 0; implies --camera)\n"
      "controller:\n"
      "  --kpp K --kpf K --kif K   composite controller gains (default 0.1, 0.02, 0)\n"
      "  --feedforward        velocity feed-forward (default on): the planned object motion moves the\n"
      "                       contacts at gain 1, kPp acts on the tracking error alone\n"
      "  --max-speed V,W      object correction limits: pose error per cycle at most V*dt [m], W*dt [rad]\n"
      "                       (default 0.05,3; the fingers move kPp of it per cycle)\n"
      "  --paper-law          the paper's position law: kPp 0.3 of the step to the plan at t + dt, no\n"
      "                       feed-forward, --max-speed 0.05,1 (later options override it)\n"
      "  --grip F             desired grip force per finger [N] (default 1)\n"
      "  --planner NAME       general | paper (default general)\n"
      "  --balance-weight W   general planner: weight of the force balance against the desired forces\n"
      "                       (default 100; the library's default 1e4 balances almost exactly)\n"
      "  --balance-moment     general planner: balance the moment of the normal forces about the object too\n"
      "  --rigid-reject S     remove the share S in [0, 1] of the force loop's rigid object motion\n"
      "                       (the least-squares twist of the force parts; default 0, the paper)\n"
      "  --grasp-on-pose M    a grasp for the object's measured pose before the fingers close (pose-aware,\n"
      "                       against an --offset): carry (the plan moved with the object) or replan (a new\n"
      "                       plan for the object where it is); default off, the plan as it is\n"
      "  --task-grasp         plan the grasp with room for the task: the postures with the fingertips carried\n"
      "                       to the task's extremes count in the planner's joint margin\n"
      "  --cold-start         the controller starts from the measured angles, not the squeeze's targets\n"
      "                       (drops the grip's preload at the hand-over; for comparison)\n"
      "  --joint-limit J=LO,HI  change finger joint J's limits [rad] for this run (repeatable; what-if runs,\n"
      "                       e.g. THJ5=-1.0472,1.5 for a thumb with more range)\n"
      "  --uniform-squeeze    squeeze every finger to --grip and the thumb to their balance, and hold those\n"
      "                       (the paper; default: shares that also balance the contacts' moment)\n"
      "  --squeeze-ends R     with the balanced squeeze: the two outer fingers along x_r start from\n"
      "                       (1 + R) of the grip, the ones between from less (same sum; default 0)\n"
      "  --grip-adapt         grip adaptation: raise the desired forces (up to 3x) while a contact slips\n"
      "                       (> 4 mm/s over the object) or the object is more than 2 mm off its target\n"
      "                       (an extension of the paper's method)\n"
      "  --release-grip S[,DELAY,RATE]  a firm grip at the release: squeeze with S x --grip, then (no slip\n"
      "                       for DELAY s) relax to --grip at RATE x per second; a slip raises it as\n"
      "                       --grip-adapt does (with --grip-adapt a stray too; default off; 1,0.25 when\n"
      "                       only S is given)\n"
      "  --relax-repeat       with --release-grip: relax again after each quiet DELAY (default: a slip\n"
      "                       once the grip falls ends the relaxation)\n"
      "  --load-comp          load compensation: the planned forces push the object back toward its target\n"
      "                       (a PI law on its position error; carries an unknown weight on the normal forces)\n"
      "  --load-gains KP,KI,MAX  its gains [N/m, N/(m s), N] (default 100,1000,5; implies --load-comp)\n"
      "  --coupled            the coupled hand: one actuator per J1 + J2 (rigid split J1 = J2), IK in actuated\n"
      "                       coordinates\n"
      "  --period T           control period [s] (default 0.001)\n"
      "  --servo KP,KD        the simulated hand's joint servos: stiffness [N m/rad], damping [N m s/rad]\n"
      "                       (default 2,0.03)\n"
      "faults (times from the start of phase 2):\n"
      "  --offset X,Y,Z,RX,RY,RZ  object offset from the planned grasp pose, reference frame [m, rad]\n"
      "                       (one that puts the object within 1 mm of the palm's face, or into it, is\n"
      "                       moved back to 1 mm in front of it)\n"
      "  --stale T,K          at T [s] the controller gets the same (stale, stamped) measurement for K cycles\n"
      "  --impulse T,JX,JY,JZ at T [s] an impulse on the object [N s], reference frame (one cycle's force)\n"
      "  --add-mass T,M       at T [s] the object's weight grows by that of M [kg] (inertia unchanged)\n"
      "  --stuck F,T,D        finger F's servos (0 FF .. 4 TH) keep their targets from T [s] for D [s]\n"
      "output:\n"
      "  --out DIR            write DIR/log.csv (every cycle) and DIR/summary.json (default: results)\n"
      "  --visualize          show the run in Simbody's visualizer (needs a display; without one the run\n"
      "                       goes on without it and says so)\n"
      "  --help\n");
}

ParsedArgs parseExperimentArgs(const std::vector<std::string>& args, ExperimentOptions& config) {
  ParsedArgs r;
  const auto fail = [&r](const std::string& message) {
    r.ok = false;
    r.error = message;
    return r;
  };
  const int argc = int(args.size());
  for (int i = 0; i < argc; ++i) {
    const std::string arg = args[std::size_t(i)];
    if (arg == "--help" || arg == "-h") {
      r.help = true;
      return r;
    }
    if (arg == "--coupled") {
      config.hand.coupled = true;
      continue;
    }
    if (arg == "--task-grasp") {
      config.grasp.task_aware = true;
      continue;
    }
    if (arg == "--paper-law") {
      usePaperLaw(config);
      continue;
    }
    if (arg == "--feedforward") {
      config.controller.velocity_feedforward = true;
      continue;
    }
    if (arg == "--cold-start") {
      config.controller.cold_start = true;
      continue;
    }
    if (arg == "--uniform-squeeze") {
      config.grasp.options.balance_moment = false;
      continue;
    }
    if (arg == "--relax-repeat") {
      config.controller.relax_once = false;
      continue;
    }
    if (arg == "--grip-adapt") {
      config.controller.grip_adaptation = true;
      continue;
    }
    if (arg == "--balance-moment") {
      config.controller.balance_moment = true;
      continue;
    }
    if (arg == "--load-comp") {
      config.controller.load.enabled = true;
      continue;
    }
    if (arg == "--tactile") {
      config.sensing.noise.tactile_array = true;
      continue;
    }
    if (arg == "--visualize") {
      config.sim.visualize = true;
      continue;
    }
    if (arg == "--camera") {  // an optional value: the next argument unless it is an option
      config.sensing.camera.enabled = true;
      if (i + 1 >= argc || args[std::size_t(i + 1)].rfind("--", 0) == 0) continue;
      std::vector<double> v;
      const std::string value = args[std::size_t(++i)];
      if (!numbers(value, &v, 2) || !(v[0] > 0 && v[0] <= 1000) || !(v[1] >= 0 && v[1] <= 1))
        return fail("--camera needs RATE,LATENCY with RATE in (0, 1000] Hz and LATENCY in [0, 1] s, or no value");
      config.sensing.camera.rate = v[0];
      config.sensing.camera.latency = v[1];
      continue;
    }
    if (i + 1 >= argc) return fail("unknown option or missing value: " + arg);
    const std::string value = args[std::size_t(++i)];
    std::vector<double> v;
    double x = 0;
    const bool is_number = number(value.c_str(), &x);
    const auto positive = [&](double* target) {
      if (!is_number || !(x > 0)) return false;
      *target = x;
      return true;
    };
    if (arg == "--object") {
      if (value == "sphere")
        config.sim.object.shape = inhand_sim::ObjectShape::kSphere;
      else if (value == "cylinder")
        config.sim.object.shape = inhand_sim::ObjectShape::kCylinder;
      else if (value == "box")
        config.sim.object.shape = inhand_sim::ObjectShape::kBox;
      else if (value == "ellipsoid")
        config.sim.object.shape = inhand_sim::ObjectShape::kEllipsoid;
      else
        return fail("unknown object '" + value + "'");
    } else if (arg == "--radius") {
      if (!positive(&config.sim.object.radius)) return fail("--radius needs a positive number");
    } else if (arg == "--height") {
      if (!positive(&config.sim.object.height)) return fail("--height needs a positive number");
    } else if (arg == "--mesh-edge") {
      if (!positive(&config.sim.object.mesh_edge) || x < 2e-4) return fail("--mesh-edge needs a number >= 0.0002 m");
    } else if (arg == "--soft-finger") {
      if (!is_number || !(x >= 0 && x <= 10)) return fail("--soft-finger needs a number in [0, 10]");
      config.sim.contact.soft_finger = x;
    } else if (arg == "--slip-velocity") {
      if (!is_number || !(x >= 1e-6 && x <= 0.1)) return fail("--slip-velocity needs a number in [1e-6, 0.1] m/s");
      config.sim.contact.transition_velocity = x;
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
      if (value == "translate")
        config.task.kind = inhand_sim::Task::kTranslate;
      else if (value == "rotate")
        config.task.kind = inhand_sim::Task::kRotate;
      else if (value == "translate+rotate")
        config.task.kind = inhand_sim::Task::kTranslateAndRotate;
      else if (value == "hold")
        config.task.kind = inhand_sim::Task::kHold;
      else if (value == "waypoints")
        config.task.kind = inhand_sim::Task::kWaypoints;
      else
        return fail("unknown task '" + value + "'");
    } else if (arg == "--amplitude") {
      if (!is_number || std::abs(x) > 0.03) return fail("--amplitude needs a number within +-0.03 m");
      config.task.translation = x;
    } else if (arg == "--angle") {
      if (!is_number || std::abs(x) > 0.6) return fail("--angle needs a number within +-0.6 rad");
      config.task.rotation = x;
    } else if (arg == "--move-time") {
      if (!positive(&config.task.move_time)) return fail("--move-time needs a positive number");
    } else if (arg == "--duration") {
      if (!positive(&config.task.hold_time)) return fail("--duration needs a positive number");
    } else if (arg == "--waypoints") {
      std::size_t start = 0;
      config.task.waypoints.clear();
      while (start < value.size()) {
        const std::size_t semi = value.find(';', start);
        const std::string item = value.substr(start, semi == std::string::npos ? std::string::npos : semi - start);
        if (!numbers(item, &v, 7) || !(v[6] > 0))
          return fail("--waypoints: each item needs x,y,z,rx,ry,rz,T with T > 0");
        inhand_sim::Waypoint w;
        w.translation = Eigen::Vector3d(v[0], v[1], v[2]);
        w.rotation = Eigen::Vector3d(v[3], v[4], v[5]);
        w.duration = v[6];
        config.task.waypoints.push_back(w);
        if (semi == std::string::npos) break;
        start = semi + 1;
      }
      if (config.task.waypoints.empty() || config.task.waypoints.size() > kMaxWaypoints)
        return fail("--waypoints needs 1 to " + std::to_string(kMaxWaypoints) + " items");
    } else if (arg == "--noise") {
      if (value == "none") {
        config.sensing.noise.position_sigma = config.sensing.noise.force_sigma = 0;
      } else if (value == "paper") {
        const auto paper = inhand_sim::NoiseOptions::paper();
        config.sensing.noise.position_sigma = paper.position_sigma;
        config.sensing.noise.force_sigma = paper.force_sigma;
      } else if (numbers(value, &v, 2) && v[0] >= 0 && v[1] >= 0) {
        config.sensing.noise.position_sigma = v[0];
        config.sensing.noise.force_sigma = v[1];
      } else {
        return fail("--noise needs none, paper or SIGMA_POS,SIGMA_FORCE");
      }
    } else if (arg == "--dropout") {
      if (!numbers(value, &v, 2) || v[0] < 0 || v[0] > 1 || v[1] < 1)
        return fail("--dropout needs P,K with 0 <= P <= 1, K >= 1");
      config.sensing.noise.dropout_probability = v[0];
      config.sensing.noise.dropout_cycles = int(v[1]);
    } else if (arg == "--seed") {
      if (!is_number || x < 0) return fail("--seed needs a non-negative integer");
      config.sensing.noise.seed = config.sensing.camera.seed = std::uint64_t(x);
    } else if (arg == "--camera-noise") {
      if (!numbers(value, &v, 2) || !(v[0] >= 0 && v[0] <= 0.1) || !(v[1] >= 0 && v[1] <= 1))
        return fail("--camera-noise needs SIGMA_POS,SIGMA_ROT within [0, 0.1] m and [0, 1] rad");
      config.sensing.camera.enabled = true;
      config.sensing.camera.position_sigma = v[0];
      config.sensing.camera.rotation_sigma = v[1];
    } else if (arg == "--occlusion") {
      if (!is_number || !(x >= 0 && x <= 100)) return fail("--occlusion needs a rate in [0, 100] per second");
      config.sensing.camera.enabled = true;
      config.sensing.camera.occlusion_rate = x;
    } else if (arg == "--max-speed") {
      if (!numbers(value, &v, 2) || !(v[0] > 0) || !(v[1] > 0)) return fail("--max-speed needs V,W > 0");
      config.controller.motion.max_linear_speed = v[0];
      config.controller.motion.max_angular_speed = v[1];
    } else if (arg == "--kpp" || arg == "--kpf" || arg == "--kif") {
      if (!is_number || x < 0) return fail(arg + " needs a non-negative number");
      (arg == "--kpp" ? config.controller.kPp : arg == "--kpf" ? config.controller.kPf : config.controller.kIf) = x;
    } else if (arg == "--squeeze-ends") {
      if (!is_number || !(x >= 0 && x <= 1)) return fail("--squeeze-ends needs a number in [0, 1]");
      config.grasp.options.end_share = x;
    } else if (arg == "--grip") {
      if (!positive(&config.grasp.options.grip_force)) return fail("--grip needs a positive number");
    } else if (arg == "--planner") {
      if (value != "paper" && value != "general") return fail("--planner needs paper or general");
      config.controller.paper_planner = value == "paper";
    } else if (arg == "--grasp-on-pose") {
      if (value == "carry")
        config.grasp.on_pose = inhand_sim::GraspOnPose::kCarry;
      else if (value == "replan")
        config.grasp.on_pose = inhand_sim::GraspOnPose::kReplan;
      else if (value == "off")
        config.grasp.on_pose = inhand_sim::GraspOnPose::kOff;
      else
        return fail("--grasp-on-pose needs carry, replan or off");
    } else if (arg == "--joint-limit") {
      const std::size_t eq = value.find('=');
      const std::string name = eq == std::string::npos ? std::string() : value.substr(0, eq);
      const auto hand = inhand::shadowHand<double>();
      if (hand.fingerOfJoint(hand.jointIndex(name)) < 0 || !numbers(value.substr(eq + 1), &v, 2) || !(v[0] < v[1]))
        return fail("--joint-limit needs J=LO,HI with J a finger joint of the hand (e.g. THJ5) and LO < HI");
      config.hand.joint_limits.push_back({name, v[0], v[1]});
    } else if (arg == "--rigid-reject") {
      if (!is_number || !(x >= 0 && x <= 1)) return fail("--rigid-reject needs a share in [0, 1]");
      config.controller.force_rigid_rejection = x;
    } else if (arg == "--balance-weight") {
      if (!positive(&config.controller.balance_weight)) return fail("--balance-weight needs a positive number");
    } else if (arg == "--release-grip") {
      const bool three = numbers(value, &v, 3);
      if ((!three && !numbers(value, &v, 1)) || !(v[0] >= 1) || !std::isfinite(v[0]) ||
          (three && (!(v[1] >= 0) || !(v[2] > 0) || !std::isfinite(v[2]))))
        return fail("--release-grip needs S[,DELAY,RATE]: S >= 1, DELAY >= 0 [s], RATE > 0 [1/s]");
      config.controller.release_scale = v[0];
      if (three) {
        config.controller.relax_delay = v[1];
        config.controller.relax_rate = v[2];
      }
    } else if (arg == "--load-gains") {
      if (!numbers(value, &v, 3) || v[0] < 0 || v[1] < 0 || v[2] < 0)
        return fail("--load-gains needs KP,KI,MAX, all >= 0");
      config.controller.load.enabled = true;
      config.controller.load.stiffness = v[0];
      config.controller.load.integral_gain = v[1];
      config.controller.load.max_force = v[2];
    } else if (arg == "--servo") {
      if (!numbers(value, &v, 2) || !(v[0] > 0) || v[1] < 0) return fail("--servo needs KP,KD with KP > 0, KD >= 0");
      config.sim.servo.kp = v[0];
      config.sim.servo.kd = v[1];
    } else if (arg == "--period") {
      if (!is_number || !(x >= 1e-4 && x <= 0.02)) return fail("--period needs a number in [0.0001, 0.02] s");
      config.controller.period = x;
    } else if (arg == "--out") {
      r.out_dir = value;
    } else if (arg == "--offset") {
      if (!numbers(value, &v, 6) || std::abs(v[0]) > 0.02 || std::abs(v[1]) > 0.02 || std::abs(v[2]) > 0.02 ||
          std::abs(v[3]) > 0.5 || std::abs(v[4]) > 0.5 || std::abs(v[5]) > 0.5)
        return fail("--offset needs X,Y,Z,RX,RY,RZ within +-0.02 m and +-0.5 rad");
      config.grasp.object_offset.translation = Eigen::Vector3d(v[0], v[1], v[2]);
      config.grasp.object_offset.rotation = inhand::expSO3<double>(Eigen::Vector3d(v[3], v[4], v[5]));
    } else if (arg == "--stale") {
      if (!numbers(value, &v, 2) || v[0] < 0 || v[1] < 1) return fail("--stale needs T,K with T >= 0, K >= 1");
      config.faults.stale_start = v[0];
      config.faults.stale_cycles = int(v[1]);
    } else if (arg == "--impulse") {
      if (!numbers(value, &v, 4) || v[0] < 0) return fail("--impulse needs T,JX,JY,JZ with T >= 0");
      config.faults.impulse_time = v[0];
      config.faults.impulse = Eigen::Vector3d(v[1], v[2], v[3]);
    } else if (arg == "--add-mass") {
      if (!numbers(value, &v, 2) || v[0] < 0 || v[1] < 0) return fail("--add-mass needs T,M with T >= 0, M >= 0");
      config.faults.mass_change_time = v[0];
      config.faults.added_mass = v[1];
    } else if (arg == "--stuck") {
      if (!numbers(value, &v, 3) || v[0] < 0 || v[0] > 4 || v[0] != std::floor(v[0]) || v[1] < 0 || v[2] <= 0)
        return fail("--stuck needs F,T,D with finger F in 0..4, T >= 0, D > 0");
      config.faults.stuck_finger = int(v[0]);
      config.faults.stuck_start = v[1];
      config.faults.stuck_duration = v[2];
    } else {
      return fail("unknown option " + arg);
    }
  }
  if (config.task.kind == inhand_sim::Task::kWaypoints && config.task.waypoints.empty())
    return fail("--task waypoints needs --waypoints");
  r.ok = true;
  return r;
}

}  // namespace inhand_sim
