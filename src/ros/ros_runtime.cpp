#include "ros/ros_runtime.hpp"

#include <cstdlib>

#include <ros/ros.h>

#include "common/errors.hpp"

namespace ilosa::ros_bridge {

RosRuntime::RosRuntime(const std::string& node_name, double master_timeout_s) {
  ros::M_string remappings;
  // The program handles SIGINT/SIGTERM itself (it stops its loop, sends a safe last command
  // and prints a summary); roscpp's handler would only shut the node down.
  ros::init(remappings, node_name, ros::init_options::NoSigintHandler);
  const char* uri = std::getenv("ROS_MASTER_URI");
  ros::master::setRetryTimeout(ros::WallDuration(0.2));
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(master_timeout_s);
  while (!ros::master::check()) {
    require(ros::WallTime::now() < deadline, "no ROS master answers at ROS_MASTER_URI=",
            uri != nullptr ? uri : "(unset: http://localhost:11311)", " within ", master_timeout_s,
            " s; start roscore or set ROS_MASTER_URI");
    ros::WallDuration(0.1).sleep();
  }
  node_ = std::make_unique<ros::NodeHandle>();
}

RosRuntime::~RosRuntime() {
  if (spinner_) spinner_->stop();
  spinner_.reset();
  node_.reset();
  ros::shutdown();
}

ros::NodeHandle& RosRuntime::node() { return *node_; }

bool RosRuntime::ok() const { return ros::ok(); }

void RosRuntime::start_spinning() {
  if (spinner_) return;
  spinner_ = std::make_unique<ros::AsyncSpinner>(1);
  spinner_->start();
}

}  // namespace ilosa::ros_bridge
