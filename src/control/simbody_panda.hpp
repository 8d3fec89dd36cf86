#pragma once
// The simulated Franka Panda: Simbody multibody dynamics of the 7 links, the hand and the TCP
// under gravity, with joint stops and optional Gaz friction, driven by the Cartesian impedance
// controller at a fixed 1 kHz and a policy hook at 100 Hz. Time stepping is the simulator's own
// fixed-step semi-implicit (symplectic) Euler on top of Simbody's realize-to-acceleration,
// optionally with substeps per control tick for stiff contact (docs/control.md explains why).
//
//   SimbodyPanda robot;                                  // start pose, impedance mode
//   ImpedanceCommand cmd = robot.command();
//   cmd.p_WD += Eigen::Vector3d(0, 0.05, 0);
//   robot.set_command(cmd);
//   robot.run(2.0);                                      // 2000 control ticks
//
// Simbody stays inside the .cpp files (pimpl).
#include <memory>
#include <string>
#include <vector>

#include "control/cartesian_impedance_controller.hpp"
#include "control/external_forces.hpp"
#include "control/motion_peaks.hpp"
#include "control/panda_model.hpp"
#include "control/reflexes.hpp"
#include "control/robot.hpp"
#include "control/scene.hpp"
#include "control/table.hpp"

namespace ilosa::control {

enum class ControllerModel {
  kNominal,  ///< PandaModel (the nominal arm, as the real robot's model): fast, the default
  kSimbody,  ///< Simbody's own M, J, C, g of the simulated arm (slower; for cross-checks)
};

struct SimbodyPandaOptions {
  /// Control period (s): 1 kHz as the real Panda.
  double control_period_s = 0.001;
  /// The policy runs every `policy_decimation` control ticks (10 → 100 Hz).
  int policy_decimation = 10;
  /// Dynamics substeps per control tick; raise it for stiff contact or light bodies (the torque
  /// is held). Explicit stepping is stable while ω·h < 2 for every contact (ω = √(k/m)).
  int substeps = 1;
  /// Speeds above these mean the explicit step went unstable (too stiff a contact for
  /// `substeps`): run() throws ilosa::NumericalError instead of going on. A heuristic guard, not
  /// a proof of stability (an unstable brick contact at 1e7 Pa launches a box at ~17 m/s).
  /// Joints in rad/s (a passive arm tumbling without stops reaches 80); scene bodies per
  /// generalized speed, m/s or rad/s (task objects move below 5; a 1 m fall ends at 4.4 m/s).
  double divergence_joint_speed_rad_per_s = 200.0;
  double divergence_body_speed = 10.0;
  /// Initial joint positions (rad).
  Vector7d q_initial_rad = panda_parameters().q_start_rad;
  bool gravity = true;
  /// Joint stops at the Panda's limits (Simbody MobilityLinearStop). Stiffness per joint
  /// (Nm/rad) is k = I_min ω² with I_min the smallest apparent inertia of the joint over the
  /// workspace (1/(M⁻¹)_ii) and ω = 400 rad/s, so that ω·h = 0.4 at h = 1 ms keeps the explicit
  /// step stable; dissipation (Hunt–Crossley, s/rad) stays stable up to impacts of ~20 rad/s.
  bool joint_stops = true;
  Vector7d stop_stiffness_nm_per_rad =
      (Vector7d() << 6e3, 6e4, 3e3, 1.5e4, 2e3, 4e3, 8e2).finished();
  double stop_dissipation_s_per_rad = 0.2;
  /// Gaz et al. joint friction (off by default: the real robot's controller sees it, but the
  /// paper's experiments are not about it).
  bool joint_friction = false;
  /// The robot's own limits below the controller (reflexes.hpp): a broken one stops the arm on
  /// its brakes until set_joint_state (the error recovery).
  ReflexMode reflexes = ReflexMode::kFranka;
  CartesianLimits cartesian_limits;
  CollisionThresholds collision_thresholds;
  /// The table plane the links and held objects collide with (table.hpp).
  TableOptions table;
  /// false: zero motor torque (a passive arm), for tests of the bare dynamics.
  bool controller_enabled = true;
  ControllerModel controller_model = ControllerModel::kNominal;
  CartesianImpedanceOptions controller;
  /// Gripper finger speed (m/s) towards the commanded width.
  double gripper_speed_m_per_s = 0.05;
  double gripper_width_initial_m = 0.08;

  void validate() const;
};

/// Cost split of the control ticks run so far (steady clock, so inflated on a loaded machine).
struct TickTiming {
  long ticks = 0;
  double model_s = 0.0;       ///< model update (FK, J, M, C, g) and state filling
  double controller_s = 0.0;  ///< controller law and wrench sources
  double dynamics_s = 0.0;    ///< Simbody realize to acceleration (forces, contact, dynamics)
  double stepping_s = 0.0;    ///< integrator bookkeeping: state updates, quaternions, time
};

class SimbodyPanda final : public Robot {
 public:
  explicit SimbodyPanda(const SimbodyPandaOptions& options = {});
  ~SimbodyPanda() override;

  // Robot interface.
  const RobotState& state() const override;
  void set_command(const ImpedanceCommand& command) override;
  const ImpedanceCommand& command() const override;
  void set_mode(ControlMode mode) override;
  ControlMode mode() const override;
  void set_gripper_width(double width_m) override;
  void run(double duration_s, const PolicyCallback& policy = nullptr) override;
  double control_period_s() const override;
  double policy_period_s() const override;

  /// Runs `ticks` control ticks (the policy is called on ticks that are multiples of the
  /// decimation, counted from the start of the simulation).
  void run_ticks(long ticks, const PolicyCallback& policy = nullptr);

  // Scene: all of it must be added before the first run()/state() (then it is frozen).
  BodyId add_body(const BodySpec& spec);
  /// A half-space fixed in W: the solid is on the side opposite `n_W` (outward unit normal).
  void add_half_space(const Eigen::Vector3d& p_W, const Eigen::Vector3d& n_W,
                      const ContactMaterialSpec& material);
  /// A contact shape on the hand; X_BS is given in the TCP frame E.
  void add_hand_shape(const ContactShape& shape_E);
  void add_scene_force(SceneForce force);
  /// Every body, half-space and hand shape added so far, as given.
  const SceneContents& scene_contents() const;
  /// Kinematics of a scene body (or kHand) now.
  BodyKinematics body(BodyId id) const;
  /// Moves a free scene body (pose and velocity), e.g. to reset a task.
  void set_body(BodyId id, const BodyKinematics& kinematics);

  /// External wrench sources at the TCP (evaluated each control tick; summed).
  void add_tcp_wrench_source(std::shared_ptr<TcpWrenchSource> source);
  void clear_tcp_wrench_sources();

  /// A sphere on the held object (centre in the TCP frame E) that the table stops too, e.g. a
  /// plug's tip; before the first run().
  /// `collides_with_boxes` false: the table only (a tool whose contact the task models itself).
  void add_held_sphere(const Eigen::Vector3d& p_E_m, double radius_m,
                       bool collides_with_boxes = true);

  /// A box fixed in W that every link's sphere and the held spheres collide with (table.hpp),
  /// before the first run(); returns its index.
  int add_obstacle_box(const ObstacleBox& box);
  /// The box's force on the arm and what it holds at the last force evaluation (N, in W).
  Eigen::Vector3d obstacle_force_W(int index) const;

  /// A box on a free scene body (`box_B` along the body's axes, in its frame: a box to push)
  /// that every link's sphere and the held spheres collide with as with an obstacle box; the
  /// opposite force acts on the body. Before the first run(); returns its index.
  int add_body_box(BodyId body, const ObstacleBox& box_B);
  /// The body box's force on the arm and what it holds at the last force evaluation (N, in W).
  Eigen::Vector3d body_box_force_W(int index) const;

  /// The reflex that stopped the arm, if one did since the last set_joint_state.
  const std::optional<Reflex>& reflex() const;

  /// The arm's peak accelerations since the last reset_motion_peaks (motion_peaks.hpp: measured,
  /// not a reflex), over the ticks the arm moved on its motors or freely (not on its brakes).
  const MotionPeaks& motion_peaks() const;
  void reset_motion_peaks();

  /// Sets the joint state (and time keeps running); the controller's torque memory is reset.
  /// It is also the error recovery after a reflex: the brakes let go.
  void set_joint_state(const Vector7d& q_rad, const Vector7d& qd_rad_per_s);

  /// Total mechanical energy (kinetic + gravity + stop potential) and kinetic energy (J).
  double total_energy() const;
  double kinetic_energy() const;

  /// The Simbody-side model of the arm (M, J, C, g from Simbody itself) for any q.
  RobotModel& simbody_model();
  /// The nominal model the state and (by default) the controller use.
  const PandaModel& nominal_model() const;
  const ControllerOutput& controller_output() const;
  const SimbodyPandaOptions& options() const;
  const TickTiming& timing() const;
  void set_timing_enabled(bool enabled);
  long tick_count() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ilosa::control
