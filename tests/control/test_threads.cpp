// One const hand model shared by several controllers, each stepping on its
// own thread: built with ThreadSanitizer, which fails the test on a data race,
// and every thread's run equals the same run on one thread.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "spring_grasp.hpp"
#include "test_support.hpp"

namespace {

using Controller = inhand::HierarchicalController<double, 5, 5>;

/// A closed loop on the spring grasp with @p model; the last command.
Eigen::VectorXd run(const inhand::ShadowHandModel<double>& model, double grip, int cycles) {
  inhand_test::SpringGrasp grasp{model, inhand_test::shadowGraspPose(model), {0, 1, 2, 4}, 0.5};
  Controller::Options config(model);
  for (auto& f : config.desired_force) f = grip;
  config.grip.enabled = true;
  config.load.enabled = true;
  config.force_rigid_rejection = 0.5;
  Controller controller(model, config);
  Controller::Input in(model);
  Controller::Output out(model);
  double t = 0;
  for (int k = 0; k < cycles; ++k) {
    grasp.measure(in, t);
    if (!inhand::isUsable(controller.step(in, out))) ADD_FAILURE() << "cycle " << k;
    grasp.apply(out.q_target);
    t += 0.001;
  }
  return out.q_target;
}

TEST(Threads, ControllersShareOneConstModel) {
  const inhand::ShadowHandModel<double> model = inhand::shadowHand<double>();
  constexpr int kThreads = 4, kCycles = 300;
  std::vector<Eigen::VectorXd> reference, threaded(kThreads);
  for (int i = 0; i < kThreads; ++i) reference.push_back(run(model, 0.8 + 0.1 * i, kCycles));
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i)
    threads.emplace_back([&, i] { threaded[std::size_t(i)] = run(model, 0.8 + 0.1 * i, kCycles); });
  for (auto& t : threads) t.join();
  for (int i = 0; i < kThreads; ++i) EXPECT_EQ(threaded[std::size_t(i)], reference[std::size_t(i)]) << i;
}

}  // namespace
