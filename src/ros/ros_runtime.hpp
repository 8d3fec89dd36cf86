#pragma once
// One ROS 1 node per process: ros::init with the node's name, a check that the master named by
// ROS_MASTER_URI answers (a clear error instead of roscpp's endless retries), and the spinner
// that runs every subscription callback on its own thread.
#include <memory>
#include <string>

namespace ros {
class AsyncSpinner;
class NodeHandle;
}  // namespace ros

namespace ilosa::ros_bridge {

class RosRuntime {
 public:
  /// Throws ilosa::InvalidInput when the master does not answer within `master_timeout_s`
  /// (naming ROS_MASTER_URI and its value). Signals are the program's: roscpp installs no SIGINT
  /// handler.
  RosRuntime(const std::string& node_name, double master_timeout_s = 5.0);
  ~RosRuntime();
  RosRuntime(const RosRuntime&) = delete;
  RosRuntime& operator=(const RosRuntime&) = delete;

  ros::NodeHandle& node();
  /// False after a shutdown by the master (rosnode kill).
  bool ok() const;
  /// Starts the callback thread (after all subscriptions exist).
  void start_spinning();

 private:
  std::unique_ptr<ros::NodeHandle> node_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

}  // namespace ilosa::ros_bridge
