#pragma once
// Private to src/control: the Simbody side of SimbodyPanda. Not installed, never included from a
// public header, so Simbody's headers stay inside this library.
#include <Simbody.h>

#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include "control/simbody_panda.hpp"

namespace ilosa::control::detail {

/// Torques and the TCP wrench the control loop holds constant over one control tick.
struct ActuationInputs {
  Vector7d tau_motor_nm = Vector7d::Zero();
  Vector6d F_ext_W = Vector6d::Zero();
  bool friction = false;
  const PandaParameters* params = nullptr;
  /// The arm's entries in the state's u (set once the topology is realized).
  std::array<int, kNumJoints> u_index{};
};

/// Motor torques, Gaz friction and the external TCP wrench as one Simbody force element.
class ActuationForce final : public SimTK::Force::Custom::Implementation {
 public:
  ActuationForce(const ActuationInputs& inputs,
                 const std::array<SimTK::MobilizedBody, kNumJoints>& joints,
                 const SimTK::Vec3& p_7E)
      : inputs_(inputs), joints_(joints), p_7E_(p_7E) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  const ActuationInputs& inputs_;
  std::array<SimTK::MobilizedBody, kNumJoints> joints_;
  SimTK::Vec3 p_7E_;
};

/// A box on a scene body (add_body_box): the box in the body's frame and the body.
struct BodyBox {
  SimTK::MobilizedBody body;
  ObstacleBox box_B;
};

/// The table under the arm: a penalty force on the collision spheres of the links (table.hpp).
class TableForce final : public SimTK::Force::Custom::Implementation {
 public:
  /// `box_forces` receives each obstacle box's force on the arm at every evaluation,
  /// `body_box_forces` each body box's.
  TableForce(const TableOptions& table, const std::array<SimTK::MobilizedBody, kNumJoints>& joints,
             const std::vector<CollisionSphere>& spheres, const std::vector<ObstacleBox>& boxes,
             std::vector<Eigen::Vector3d>& box_forces, const std::vector<BodyBox>& body_boxes,
             std::vector<Eigen::Vector3d>& body_box_forces)
      : table_(table),
        joints_(joints),
        spheres_(spheres),
        boxes_(boxes),
        box_forces_(box_forces),
        body_boxes_(body_boxes),
        body_box_forces_(body_box_forces) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  bool dependsOnlyOnPositions() const override { return false; }

 private:
  const TableOptions& table_;
  std::array<SimTK::MobilizedBody, kNumJoints> joints_;
  const std::vector<CollisionSphere>& spheres_;
  const std::vector<ObstacleBox>& boxes_;
  std::vector<Eigen::Vector3d>& box_forces_;
  const std::vector<BodyBox>& body_boxes_;
  std::vector<Eigen::Vector3d>& body_box_forces_;
};

/// Bodies the scene refers to by BodyId, shared by the scene API and scene forces.
struct SceneBodies {
  std::vector<SimTK::MobilizedBody> bodies;
  std::vector<bool> free;
  SimTK::MobilizedBody hand;  // link 7 with the hand
  SimTK::Transform X_7E;
  const SimTK::MobilizedBody& mobod(BodyId id) const;
  BodyKinematics kinematics(const SimTK::State& state, BodyId id) const;
};

/// A SceneForce callback as a Simbody force element.
class SceneForceElement final : public SimTK::Force::Custom::Implementation {
 public:
  SceneForceElement(SceneForce force, const SceneBodies& bodies)
      : force_(std::move(force)), bodies_(bodies) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  bool dependsOnlyOnPositions() const override { return false; }

 private:
  SceneForce force_;
  const SceneBodies& bodies_;
};

/// M, J, C and g of the simulated arm from Simbody, on a private copy of the state.
class SimbodyArmModel final : public RobotModel {
 public:
  SimbodyArmModel(const SimTK::MultibodySystem& system,
                  const std::array<SimTK::MobilizedBody, kNumJoints>& joints,
                  const SimTK::Transform& X_7E, const SimTK::State& state, double gravity);
  void update(const Vector7d& q, const Vector7d& qd) override;
  const Eigen::Isometry3d& X_WE() const override { return X_WE_; }
  const Jacobian& J_WE() const override { return J_WE_; }
  const Matrix7d& mass_matrix() const override { return M_; }
  const Vector7d& coriolis() const override { return coriolis_; }
  const Vector7d& gravity() const override { return gravity_; }

 private:
  const SimTK::MultibodySystem& system_;
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::array<SimTK::MobilizedBody, kNumJoints> joints_;
  std::array<int, kNumJoints> u_index_{};
  SimTK::Transform X_7E_;
  SimTK::State state_;
  double gravity_m_per_s2_;
  Eigen::Isometry3d X_WE_ = Eigen::Isometry3d::Identity();
  Jacobian J_WE_ = Jacobian::Zero();
  Matrix7d M_ = Matrix7d::Identity();
  Vector7d coriolis_ = Vector7d::Zero();
  Vector7d gravity_ = Vector7d::Zero();
};

Eigen::Isometry3d to_eigen(const SimTK::Transform& X);
SimTK::Transform to_simtk(const Eigen::Isometry3d& X);
inline SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return SimTK::Vec3(v[0], v[1], v[2]); }
inline Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
SimTK::MassProperties to_simtk(const BodyInertia& body);

}  // namespace ilosa::control::detail

namespace ilosa::control {

class SimbodyPanda::Impl {
 public:
  Impl(SimbodyPanda& owner, const SimbodyPandaOptions& options);

  void ensure_initialized();
  void tick(const PolicyCallback& policy);
  void step_dynamics(double h);
  void refresh_state();
  void check_divergence() const;
  void reset_controller();
  void require_scene_open(const char* what) const;
  void ensure_contact();
  void check_reflexes();
  void measure_external_torques();
  static Vector6d wrench_at_tcp(const Jacobian& J, const Vector7d& tau_ext);
  void hold_on_brakes();

  SimbodyPanda& owner;
  SimbodyPandaOptions options;
  PandaParameters params;
  PandaModel nominal;
  CartesianImpedanceController controller;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::unique_ptr<SimTK::ContactTrackerSubsystem> tracker;
  std::unique_ptr<SimTK::CompliantContactSubsystem> contact;
  SimTK::ContactCliqueId fixed_clique;
  std::array<SimTK::MobilizedBody, kNumJoints> joints;
  detail::SceneBodies scene;
  std::vector<BodyKinematics> scene_initial;
  SceneContents contents;
  detail::ActuationInputs actuation;

  SimTK::State state;
  bool initialized = false;
  bool identity_kinematics = true;        // q̇ = u (pins only, no quaternions)
  std::array<int, kNumJoints> q_index{};  // the arm's entries in the state's q
  std::array<int, kNumJoints> u_index{};
  SimTK::Vector udot, qdot, zdot;
  std::unique_ptr<detail::SimbodyArmModel> arm_model;

  RobotState robot_state;
  /// The table's spheres: the options' and those of held objects (add_held_sphere).
  std::vector<CollisionSphere> table_spheres;
  /// Boxes fixed in W the same spheres collide with, and their forces on the arm (last
  /// evaluation).
  std::vector<ObstacleBox> obstacle_boxes;
  std::vector<Eigen::Vector3d> obstacle_forces;
  /// Boxes on free scene bodies (a box to push) and their forces on the arm.
  std::vector<detail::BodyBox> body_boxes;
  std::vector<Eigen::Vector3d> body_box_forces;
  /// The reflex that stopped the arm (until set_joint_state, the error recovery), and the
  /// joint positions the brakes hold.
  std::optional<Reflex> reflex;
  Vector7d braked_q_rad = Vector7d::Zero();
  Vector7d previous_tau_d_nm = Vector7d::Zero();
  MotionPeakTracker motion_peaks;
  std::optional<SimTK::Force::Gravity> gravity_force;
  bool sample_external_torques = false;
  Vector7d tau_ext_sampled_nm = Vector7d::Zero();
  SimTK::Vector_<SimTK::SpatialVec> body_forces;
  SimTK::Vector generalized_forces;
  std::vector<std::shared_ptr<TcpWrenchSource>> wrench_sources;
  double gripper_target_m = 0.08;
  long ticks = 0;
  bool timing_enabled = false;
  TickTiming timing;
};

}  // namespace ilosa::control
