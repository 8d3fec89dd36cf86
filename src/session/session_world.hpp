#pragma once
// What a teaching session may do to the world around the robot, when the robot is simulated:
// put robot and scene back to the start, let the task watch every tick, and apply the person's
// hand on the TCP. A real robot has none of this (the person's hand is real, nobody teleports
// the arm): its front end gives the session no world.
#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/robot.hpp"
#include "control/simbody_panda.hpp"
#include "tasks/task.hpp"

namespace ilosa::session {

class SessionWorld {
 public:
  virtual ~SessionWorld() = default;
  SessionWorld(const SessionWorld&) = delete;
  SessionWorld& operator=(const SessionWorld&) = delete;

  /// Robot and scene back to the task's start (impedance mode, holding the start pose).
  virtual void reset() = 0;
  /// Called at the start of every tick with the robot's state.
  virtual void observe(const control::RobotState& state) = 0;
  /// The person's hand: a force (N, base frame) on the TCP, held until the next call.
  virtual void set_hand_force(const Eigen::Vector3d& force_n) = 0;
  /// While a person drags the compliant arm their wrist holds the tool's orientation.
  virtual void set_wrist(bool holding, const Eigen::Quaterniond& Q_WE) = 0;
  /// The task, for display (its intent and progress), or nullptr.
  virtual const tasks::Task* task() const = 0;
  /// The simulated robot with its scene, for display (the scene's contents, the bodies' poses).
  virtual const control::SimbodyPanda& simulation() const = 0;

 protected:
  SessionWorld() = default;
};

/// A task's scene on the simulated Panda (which the caller owns and which must outlive it;
/// build_scene must have been called on it).
std::unique_ptr<SessionWorld> make_task_world(std::unique_ptr<tasks::Task> task,
                                              control::SimbodyPanda& robot);

}  // namespace ilosa::session
