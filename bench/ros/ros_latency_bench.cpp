// ros_latency_bench [--samples 1000] [--sim-seconds 20]: on its own roscore,
//  1. `ilosa ros-node --model M` with a model of N = 1000 database points, running its policy; a
//     fake robot here publishes /joint_states and a /cartesian_pose every 15 ms (each one due for
//     a learner tick) and times each until the /equilibrium_pose it causes arrives;
//  2. `ilosa sim-ros --seconds S --json` alone: its missed deadlines at 1 kHz.
// Prints one JSON object: latency median / p90 / p99 / max (s), and sim-ros's summary.
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <thread>

#include <geometry_msgs/PoseStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/String.h>
#include <nlohmann/json.hpp>

#include "learners/demonstration.hpp"
#include "learners/ilosa_learner.hpp"
#include "learners/model_file.hpp"
#include "ros/ros_runtime.hpp"
#include "ros/topics.hpp"
#include "ros_test_harness.hpp"

namespace {

using namespace ilosa;
using Clock = std::chrono::steady_clock;
namespace topics = ros_bridge::topics;

// A demonstration on a slowly drifting spiral (no repeated points) around the Panda's start.
learners::Demonstration spiral(int n) {
  learners::Demonstration d;
  d.time_s.resize(n);
  d.positions_m.resize(n, 3);
  d.orientations.resize(n, 4);
  d.gripper_width_m.setConstant(n, 0.04);
  d.joints_rad.resize(n, 7);
  for (int i = 0; i < n; ++i) {
    const double s = 0.02 * i;
    d.time_s(i) = 0.1 * i;
    d.positions_m.row(i) << 0.45 + 0.1 * std::cos(s), 0.1 * std::sin(s), 0.2 + 0.0002 * i;
    d.orientations.row(i) << 0, 1, 0, 0;
    for (int j = 0; j < 7; ++j) d.joints_rad(i, j) = 0.2 * std::sin(s + j);
  }
  return d;
}

std::string write_model(const std::string& folder, int samples, long& points) {
  learners::LearnerConfig config;
  config.optimizer = "none";  // the latency, not the training, is measured
  learners::IlosaLearner learner(config);
  learner.train(learners::build_training_set({spiral(samples)}, 1));
  points = static_cast<long>(learner.size());
  const std::string path = folder + "/model.json";
  learners::save_model(learner, path);
  return path;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, q * (v.size() - 1) + 0.5))];
}

nlohmann::json measure_latency(const ilosa::test::RosMaster& master, int samples, int poses) {
  long points = 0;
  const std::string model = write_model(master.folder(), samples, points);
  ilosa::test::ChildProcess node(
      {ilosa::test::ilosa_program(), "ros-node", "--model", model, "--json"},
      master.folder() + "/ros-node.log");
  ros::NodeHandle nh;
  // The answers are read on this thread (a queue of its own, served below), so the time is
  // taken when the message is off the socket, not after a hand-over to the spinner's thread.
  ros::CallbackQueue answers;
  long received = 0;
  Clock::time_point received_at;
  ros::SubscribeOptions options = ros::SubscribeOptions::create<geometry_msgs::PoseStamped>(
      topics::kEquilibriumPose, 10,
      [&](const geometry_msgs::PoseStamped::ConstPtr&) {
        if (++received == 1) received_at = Clock::now();
      },
      ros::VoidConstPtr(), &answers);
  options.transport_hints = ros::TransportHints().tcpNoDelay();
  ros::Subscriber sub = nh.subscribe(options);
  ros::Publisher pose_pub = nh.advertise<geometry_msgs::PoseStamped>(topics::kCartesianPose, 1);
  ros::Publisher joints_pub = nh.advertise<sensor_msgs::JointState>(topics::kJointStates, 1);
  ros::Publisher command_pub = nh.advertise<std_msgs::String>(topics::kCommand, 1);
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while ((pose_pub.getNumSubscribers() == 0 || command_pub.getNumSubscribers() == 0 ||
          sub.getNumPublishers() == 0) &&
         Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  geometry_msgs::PoseStamped pose;
  pose.header.frame_id = topics::kBaseFrame;
  pose.pose.orientation.x = 1.0;
  sensor_msgs::JointState joints;
  joints.position = {0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.02, 0.02};
  auto publish_state = [&](int k) {
    pose.pose.position.x = 0.45 + 0.05 * std::cos(0.01 * k);
    pose.pose.position.y = 0.05 * std::sin(0.01 * k);
    pose.pose.position.z = 0.25;
    joints_pub.publish(joints);
    pose_pub.publish(pose);
  };
  for (int k = 0; k < 20; ++k) {  // the node has a state before it runs
    publish_state(k);
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
  }
  std_msgs::String run;
  run.data = "run";
  command_pub.publish(run);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));

  std::vector<double> latencies;
  long lost = 0;
  for (int k = 0; k < poses; ++k) {
    answers.callAvailable();  // an answer to an earlier pose must not count for this one
    received = 0;
    const Clock::time_point sent = Clock::now();
    publish_state(k);
    const Clock::time_point give_up = sent + std::chrono::milliseconds(100);
    while (received == 0 && Clock::now() < give_up) {
      answers.callAvailable(ros::WallDuration(0.001));
    }
    if (received > 0) {
      latencies.push_back(std::chrono::duration<double>(received_at - sent).count());
    } else {
      ++lost;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
  }
  node.stop(SIGTERM, 10.0);
  nlohmann::json out;
  const std::string log = node.log();
  const std::size_t summary = log.rfind("\n{");
  if (summary != std::string::npos)
    out["ros_node_summary"] = nlohmann::json::parse(log.substr(summary + 1), nullptr, false);
  out["database_points"] = points;
  out["poses"] = poses;
  out["answered"] = latencies.size();
  out["unanswered"] = lost;
  if (!latencies.empty()) {
    out["latency_median_s"] = quantile(latencies, 0.5);
    out["latency_p90_s"] = quantile(latencies, 0.9);
    out["latency_p99_s"] = quantile(latencies, 0.99);
    out["latency_max_s"] = quantile(latencies, 1.0);
  }
  return out;
}

nlohmann::json measure_sim(const ilosa::test::RosMaster& master, double seconds) {
  ilosa::test::ChildProcess sim(
      {ilosa::test::ilosa_program(), "sim-ros", "--seconds", std::to_string(seconds), "--json"},
      master.folder() + "/sim-ros.log");
  int status = 0;
  if (!sim.wait_exit(seconds + 60.0, status)) return {{"error", "sim-ros did not finish"}};
  const std::string log = sim.log();
  const std::size_t begin = log.rfind("\n{");
  return nlohmann::json::parse(log.substr(begin == std::string::npos ? 0 : begin + 1));
}

}  // namespace

int main(int argc, char** argv) {
  int samples = 1000;
  int poses = 500;
  double sim_seconds = 20.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--samples") samples = std::stoi(argv[i + 1]);
    if (flag == "--poses") poses = std::stoi(argv[i + 1]);
    if (flag == "--sim-seconds") sim_seconds = std::stod(argv[i + 1]);
  }
  ilosa::test::RosMaster master;
  ros_bridge::RosRuntime runtime("ilosa_latency_bench");
  runtime.start_spinning();
  nlohmann::json out;
  out["ros_node"] = measure_latency(master, samples, poses);
  out["sim_ros"] = measure_sim(master, sim_seconds);
  std::cout << out.dump(1) << std::endl;
  return 0;
}
