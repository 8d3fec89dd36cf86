// The whole loop over ROS: its own roscore, `ilosa sim-ros` (the unplug task), `ilosa ros-node`
// and the scripted teacher as a node of this test (hand on /ilosa/hand_wrench for the
// demonstration, /spacenav/offset and the goal button for corrections; the demonstration's start
// and stop on /ilosa/command), the other commands through `ilosa ros-ctl`. The taught model must
// unplug and reach the goal, and agree with the same teacher and protocol run in-process on the
// session core (same success, goal error within 5 mm). Everything started here is stopped by
// destructors, also when an assertion fails.
#include <signal.h>
#include <sys/wait.h>

#include <cmath>
#include <fstream>
#include <iostream>

#include <ros/service.h>
#include <std_srvs/Trigger.h>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "learners/model_file.hpp"
#include "ros/ros_runtime.hpp"
#include "ros/topics.hpp"
#include "ros_test_harness.hpp"
#include "ros_topic_probe.hpp"
#include "session/recording.hpp"
#include "tasks/task_registry.hpp"
#include "tasks/teacher_profile.hpp"
#include "teacher_over_topics.hpp"
#include "teaching_protocol.hpp"

namespace ilosa::test {
namespace {

// The agreement, 5 mm, is a property of the real-time system and is asserted in the
// release build. Under AddressSanitizer the three processes run 2–3× slower on 2 cores and
// sim-ros misses its 1 kHz deadlines (1829 of 43 306 ticks, up to 99 ms late, in one run), which
// moves where the teacher finds the arm at rest (the ROS goal label 10.9 mm from the goal instead
// of 6–8 mm; 5.8 mm apart): there the test checks the processes, and the agreement only loosely.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kAgreementM = 0.015;
#else
constexpr double kAgreementM = 0.005;
#endif

/// `ilosa ros-ctl WORDS…`; its exit status.
int ros_ctl(const RosMaster& master, const std::vector<std::string>& words) {
  std::vector<std::string> argv = {ilosa_program(), "ros-ctl"};
  argv.insert(argv.end(), words.begin(), words.end());
  argv.push_back("--timeout");
  argv.push_back("60");
  ChildProcess ctl(argv, master.folder() + "/ros-ctl.log");
  int status = 0;
  if (!ctl.wait_exit(90.0, status)) return -1;
  if (!WIFEXITED(status)) return -1;
  if (WEXITSTATUS(status) != 0) std::cerr << "ros-ctl " << words.front() << ": " << ctl.log();
  return WEXITSTATUS(status);
}

/// Same structure, strings equal, numbers within `tolerance` (relative to max(1, |a|)).
bool numbers_agree(const nlohmann::json& a, const nlohmann::json& b, double tolerance) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>();
    const double y = b.get<double>();
    return std::abs(x - y) <= tolerance * std::max(1.0, std::abs(x));
  }
  if (a.type() != b.type() || a.size() != b.size()) return false;
  if (a.is_array()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!numbers_agree(a[i], b[i], tolerance)) return false;
    }
    return true;
  }
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!b.contains(it.key()) || !numbers_agree(it.value(), b[it.key()], tolerance)) return false;
    }
    return true;
  }
  return a == b;
}

std::string phase_of(const std::optional<std::string>& status) {
  if (!status) return "";
  return nlohmann::json::parse(*status).value("phase", std::string());
}

/// The demonstration takes ~12 s of robot time; beyond this the simulation is not keeping up.
constexpr double kDemonstrationWallLimitS = 60.0;

TEST(RosTeaching, TaughtOverTopicsUnplugsAndAgreesWithTheInProcessTeacher) {
  const TeachingProtocol protocol;
  const InProcessResult reference = teach_in_process(protocol);
  std::cout << "in-process: success " << reference.success << ", goal error "
            << reference.goal_error_m << " m, released " << reference.released << std::endl;

  RosMaster master;
  std::ofstream(master.folder() + "/in_process_model.json") << reference.model.dump(1);
  const std::string record = master.folder() + "/record";
  ChildProcess sim({ilosa_program(), "sim-ros", "--task", protocol.task, "--json"},
                   master.folder() + "/sim-ros.log");
  // A stale timeout of 0.5 s, not the 0.1 s default: on the shared 2-core CI machine the
  // simulation itself can stall for over 0.1 s, and a paused run would not be the teacher's run.
  // (The stale rule is tested in tests/transport/remote_session_test.cpp.)
  ChildProcess node(
      {ilosa_program(), "ros-node", "--task", protocol.task, "--config", protocol.learner_config,
       "--record", record, "--stale-timeout", "0.5", "--json"},
      master.folder() + "/ros-node.log");
  ros_bridge::RosRuntime runtime("ilosa_test_teacher");
  const std::unique_ptr<tasks::Task> task = tasks::make_task(protocol.task);
  TeacherOverTopics teacher(runtime.node(), *task, tasks::teacher_profile(protocol.profile),
                            protocol.seed);
  runtime.start_spinning();
  ASSERT_TRUE(teacher.wait_ready(30.0)) << sim.log();

  // Demonstrate: the node makes the controller passive, the teacher's hand drags the arm. The
  // teacher starts and stops the recording itself on the command topic (as a person does next to
  // the robot), so that the demonstration holds the same samples as in-process.
  ASSERT_TRUE(teacher.demonstrate(0, kDemonstrationWallLimitS))
      << "the demonstration did not finish within " << kDemonstrationWallLimitS
      << " s of wall-clock time\n"
      << sim.log() << node.log();
  EXPECT_EQ(teacher.progress().metrics["released"], 1.0) << "the demonstration unplugged";
  ASSERT_EQ(ros_ctl(master, {"train"}), 0) << node.log();
  EXPECT_EQ(phase_of(teacher.status()), "trained");

  // Back to the start for each round: compliant while the simulation puts the plug back, then
  // the session holds the start pose it finds.
  auto back_to_start = [&] {
    ASSERT_EQ(ros_ctl(master, {"demonstrate"}), 0) << node.log();
    std_srvs::Trigger reset;
    ASSERT_TRUE(ros::service::call(ros_bridge::topics::kSimReset, reset) && reset.response.success)
        << sim.log();
    sleep_s(0.3);
    ASSERT_EQ(ros_ctl(master, {"reset"}), 0) << node.log();
  };
  // The run's length is robot time from the node's "run"; the wall clock only limits the wait.
  const double run_wall_limit_s = 3.0 * protocol.run_s + 10.0;
  auto run = [&](bool correct) {
    teacher.expect_run(protocol.run_s, correct);
    ASSERT_EQ(ros_ctl(master, {"run"}), 0) << node.log();
    ASSERT_TRUE(teacher.wait_run(run_wall_limit_s))
        << "the run did not end within " << run_wall_limit_s << " s of wall-clock time\n"
        << sim.log() << node.log();
  };
  for (int round = 0; round < protocol.correction_rounds; ++round) {
    ASSERT_NO_FATAL_FAILURE(back_to_start());
    ASSERT_NO_FATAL_FAILURE(run(/*correct=*/true));
    ASSERT_EQ(ros_ctl(master, {"stop"}), 0) << node.log();
  }
  ASSERT_NO_FATAL_FAILURE(back_to_start());
  ASSERT_NO_FATAL_FAILURE(run(/*correct=*/false));
  const tasks::TaskProgress result = teacher.progress();
  ASSERT_EQ(ros_ctl(master, {"stop"}), 0) << node.log();
  const std::string model = master.folder() + "/model.json";
  ASSERT_EQ(ros_ctl(master, {"save", model}), 0) << node.log();
  // A command the phase does not allow is refused with exit code 2.
  EXPECT_EQ(ros_ctl(master, {"pause"}), 2);

  std::cout << "over ROS: success " << result.success << ", goal error " << result.goal_error_m
            << " m, released " << result.metrics.at("released") << "\n";
  EXPECT_TRUE(result.success) << "the taught model unplugs and reaches the goal";
  EXPECT_EQ(result.success, reference.success);
  // The same teacher in-process ends within 5 mm (the agreement). The arm settling at
  // the goal crosses the teacher's "at rest" speed a few times; the teacher labels the goal once
  // per arrival (ScriptedTeacher.LabelsTheGoalOncePerArrivalWhileTheArmSettles), so real-time
  // jitter in when it crosses does not add labels.
  std::cout << "agreement with the in-process teacher: goal error " << result.goal_error_m
            << " m over ROS vs " << reference.goal_error_m << " m in-process ("
            << std::abs(result.goal_error_m - reference.goal_error_m) * 1e3 << " mm apart)\n";
  const Eigen::Vector3d goal = task->intent(0).path.back().p_WE_m;
  auto print_labels = [&](const char* where, const std::vector<Eigen::Vector3d>& labels) {
    std::cout << "goal labels " << where << ": " << labels.size();
    for (const Eigen::Vector3d& p : labels)
      std::cout << " [" << p.transpose() << "] (" << (p - goal).norm() * 1e3
                << " mm from the goal)";
    std::cout << "\n";
  };
  print_labels("in-process", reference.goal_labels_m);
  print_labels("over ROS", teacher.goal_labels());
  EXPECT_NEAR(result.goal_error_m, reference.goal_error_m, kAgreementM);

  const int node_status = node.stop(SIGTERM, 20.0);
  EXPECT_TRUE(WIFEXITED(node_status) && WEXITSTATUS(node_status) == 0) << node.log();
  const int sim_status = sim.stop(SIGTERM, 10.0);
  EXPECT_TRUE(WIFEXITED(sim_status) && WEXITSTATUS(sim_status) == 0) << sim.log();
  std::cout << "ros-node: " << node.log() << "\nsim-ros: " << sim.log() << "\n";
  // The recording replays in another process, `ilosa teach --replay`, to the node's model byte
  // for byte.
  const std::string replayed_path = master.folder() + "/replayed-model.json";
  ChildProcess replay({ilosa_program(), "teach", "--replay", record, "--out", replayed_path},
                      master.folder() + "/replay.log");
  int replay_status = 0;
  ASSERT_TRUE(replay.wait_exit(120.0, replay_status)) << "the replay did not finish in 120 s";
  ASSERT_TRUE(WIFEXITED(replay_status) && WEXITSTATUS(replay_status) == 0) << replay.log();
  EXPECT_EQ(read_text(replayed_path), read_text(record + "/model.json"))
      << "the replay in a fresh process differs from the node's model\n"
      << replay.log();
  // In this process, which trained the in-process reference first, the same replay agrees to
  // ~1e-14 relative, not bit for bit: the training's last digits depend on what the process did
  // before (the heap's layout under OpenBLAS's kernels is the suspect; not proven), so here the
  // counters are compared exactly and the numbers to 1e-9.
  const std::unique_ptr<session::TeachingSession> replayed = session::replay_recording(record);
  ASSERT_NE(replayed->learner(), nullptr);
  const nlohmann::json replayed_model = learners::model_to_json(*replayed->learner());
  const nlohmann::json live_model = nlohmann::json::parse(read_text(record + "/model.json"));
  std::cout << "replay in this process: "
            << (replayed_model == live_model ? "identical to" : "differs in the last digits from")
            << " the node's model" << std::endl;
  EXPECT_EQ(replayed_model["counters"], live_model["counters"]);
  EXPECT_TRUE(numbers_agree(replayed_model["database"], live_model["database"], 1e-9));
  EXPECT_TRUE(numbers_agree(replayed_model["theta"], live_model["theta"], 1e-9));
}

}  // namespace
}  // namespace ilosa::test
