#include "control/simbody_panda.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "common/errors.hpp"
#include "control/detail/simbody_panda_impl.hpp"

namespace ilosa::control {

using Clock = std::chrono::steady_clock;

void SimbodyPandaOptions::validate() const {
  require(control_period_s > 0.0 && control_period_s <= 0.01,
          "simbody panda: control_period_s must be in (0, 0.01], got ", control_period_s);
  require(policy_decimation >= 1, "simbody panda: policy_decimation must be >= 1, got ",
          policy_decimation);
  require(substeps >= 1 && substeps <= 1000, "simbody panda: substeps must be in [1, 1000], got ",
          substeps);
  require(q_initial_rad.allFinite(), "simbody panda: q_initial_rad must be finite");
  require(divergence_joint_speed_rad_per_s > 0.0 && divergence_body_speed > 0.0,
          "simbody panda: divergence_joint_speed_rad_per_s and divergence_body_speed must be > 0, "
          "got ",
          divergence_joint_speed_rad_per_s, " and ", divergence_body_speed);
  require((stop_stiffness_nm_per_rad.array() > 0.0).all(),
          "simbody panda: stop_stiffness_nm_per_rad must be > 0");
  require(stop_dissipation_s_per_rad >= 0.0,
          "simbody panda: stop_dissipation_s_per_rad must be >= 0, got ",
          stop_dissipation_s_per_rad);
  require(gripper_speed_m_per_s > 0.0, "simbody panda: gripper_speed_m_per_s must be > 0, got ",
          gripper_speed_m_per_s);
  require(gripper_width_initial_m >= 0.0 && gripper_width_initial_m <= 0.08,
          "simbody panda: gripper_width_initial_m must be in [0, 0.08], got ",
          gripper_width_initial_m);
  require(std::abs(controller.control_period_s - control_period_s) < 1e-12,
          "simbody panda: controller.control_period_s (", controller.control_period_s,
          ") must equal control_period_s (", control_period_s, ")");
  controller.validate();
  table.validate();
  require(cartesian_limits.translation_m_per_s > 0.0 && cartesian_limits.rotation_rad_per_s > 0.0,
          "simbody panda: cartesian_limits must be > 0, got ", cartesian_limits.translation_m_per_s,
          " m/s and ", cartesian_limits.rotation_rad_per_s, " rad/s");
  collision_thresholds.validate();
}

namespace {

PandaParameters parameters_for(const SimbodyPandaOptions& options) {
  PandaParameters params = panda_parameters();
  if (!options.gravity) params.gravity_m_per_s2 = 0.0;
  return params;
}

}  // namespace

SimbodyPanda::Impl::Impl(SimbodyPanda& owner_in, const SimbodyPandaOptions& options_in)
    : owner(owner_in),
      options((options_in.validate(), options_in)),
      params(parameters_for(options)),
      nominal(params),
      controller(options.controller) {
  // One thread: deterministic, and Simbody's worker threads cost more than they save here.
  forces.setNumberOfThreads(1);
  if (options.gravity) {
    gravity_force = SimTK::Force::Gravity(forces, matter, -SimTK::ZAxis, params.gravity_m_per_s2);
  }
  SimTK::MobilizedBody parent = matter.updGround();
  for (int i = 0; i < kNumJoints; ++i) {
    const BodyInertia& inertia = i + 1 < kNumJoints ? params.links[i] : nominal.link7_with_hand();
    SimTK::Body::Rigid body(detail::to_simtk(inertia));
    const SimTK::Transform X_PF(SimTK::Rotation(params.joint_roll_rad[i], SimTK::XAxis),
                                detail::to_simtk(params.joint_xyz_m[i]));
    SimTK::MobilizedBody::Pin joint(parent, X_PF, body, SimTK::Transform());
    if (options.joint_stops) {
      SimTK::Force::MobilityLinearStop(
          forces, joint, SimTK::MobilizerQIndex(0), options.stop_stiffness_nm_per_rad[i],
          options.stop_dissipation_s_per_rad, params.q_min_rad[i], params.q_max_rad[i]);
    }
    joints[i] = joint;
    parent = joint;
  }
  scene.hand = joints[kNumJoints - 1];
  scene.X_7E = detail::to_simtk(nominal.X_7E());
  actuation.friction = options.joint_friction;
  actuation.params = &params;
  SimTK::Force::Custom(forces, new detail::ActuationForce(actuation, joints, scene.X_7E.p()));
  if (options.table.enabled) {
    table_spheres = options.table.spheres;
    SimTK::Force::Custom(
        forces, new detail::TableForce(options.table, joints, table_spheres, obstacle_boxes,
                                       obstacle_forces, body_boxes, body_box_forces));
  }
  fixed_clique = SimTK::ContactSurface::createNewContactClique();

  gripper_target_m = options.gripper_width_initial_m;
  robot_state.gripper_width_m = options.gripper_width_initial_m;
  robot_state.q_rad = options.q_initial_rad;
  nominal.update(options.q_initial_rad, Vector7d::Zero());
  reset_controller();
  refresh_state();
}

void SimbodyPanda::Impl::reset_controller() {
  ImpedanceCommand command = controller.command();
  if (!initialized && ticks == 0) {
    // Start holding the initial pose.
    command.p_WD = nominal.X_WE().translation();
    command.Q_WD = Eigen::Quaterniond(nominal.X_WE().linear());
    command.q_ns_rad = robot_state.q_rad;
  }
  controller.reset(command, Vector7d::Zero());
}

void SimbodyPanda::Impl::require_scene_open(const char* what) const {
  require(!initialized, "simbody panda: ", what,
          " must be added before the simulation starts (first run() or state())");
}

void SimbodyPanda::Impl::ensure_initialized() {
  if (initialized) return;
  system.realizeTopology();
  state = system.getDefaultState();
  for (int i = 0; i < kNumJoints; ++i) {
    joints[i].setOneQ(state, SimTK::MobilizerQIndex(0), robot_state.q_rad[i]);
    joints[i].setOneU(state, SimTK::MobilizerUIndex(0), robot_state.qd_rad_per_s[i]);
    q_index[i] = joints[i].getFirstQIndex(state);
    u_index[i] = joints[i].getFirstUIndex(state);
  }
  // The arm was built first: its q and u lead the state (check_divergence relies on it).
  for (int i = 0; i < kNumJoints; ++i) ILOSA_DEMAND(u_index[i] == i);
  actuation.u_index = u_index;
  identity_kinematics = true;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    if (!scene.free[b]) continue;
    identity_kinematics = false;
    scene.bodies[b].setQToFitTransform(state, detail::to_simtk(scene_initial[b].X_WB));
    const Vector6d& V = scene_initial[b].V_WB;
    scene.bodies[b].setUToFitVelocity(
        state, SimTK::SpatialVec(detail::to_simtk(Eigen::Vector3d(V.tail<3>())),
                                 detail::to_simtk(Eigen::Vector3d(V.head<3>()))));
  }
  state.setTime(static_cast<double>(ticks) * options.control_period_s);
  udot.resize(state.getNU());
  qdot.resize(state.getNQ());
  zdot.resize(state.getNZ());
  system.realize(state, SimTK::Stage::Velocity);
  arm_model = std::make_unique<detail::SimbodyArmModel>(system, joints, scene.X_7E, state,
                                                        params.gravity_m_per_s2);
  motion_peaks.restart_from(robot_state);
  initialized = true;
}

void SimbodyPanda::Impl::step_dynamics(double h) {
  const Clock::time_point t0 = timing_enabled ? Clock::now() : Clock::time_point{};
  system.realize(state, SimTK::Stage::Acceleration);
  if (sample_external_torques) {
    measure_external_torques();
    sample_external_torques = false;
  }
  const Clock::time_point t1 = timing_enabled ? Clock::now() : Clock::time_point{};
  // Semi-implicit Euler: u ← u + h u̇(q, u); q ← q + h N(q) u_new. Symplectic for the
  // conservative part, one force evaluation per step.
  udot = state.getUDot();
  if (zdot.size() > 0) zdot = state.getZDot();
  SimTK::Vector& u = state.updU();
  for (int i = 0; i < u.size(); ++i) u[i] += h * udot[i];
  if (identity_kinematics) {
    SimTK::Vector& q = state.updQ();
    for (int i = 0; i < q.size(); ++i) q[i] += h * u[i];
  } else {
    matter.multiplyByN(state, false, state.getU(), qdot);
    SimTK::Vector& q = state.updQ();
    for (int i = 0; i < q.size(); ++i) q[i] += h * qdot[i];
    matter.normalizeQuaternions(state);
  }
  if (zdot.size() > 0) {
    SimTK::Vector& z = state.updZ();
    for (int i = 0; i < z.size(); ++i) z[i] += h * zdot[i];
  }
  state.updTime() += h;
  state.autoUpdateDiscreteVariables();
  if (timing_enabled) {
    const Clock::time_point t2 = Clock::now();
    timing.dynamics_s += std::chrono::duration<double>(t1 - t0).count();
    timing.stepping_s += std::chrono::duration<double>(t2 - t1).count();
  }
}

void SimbodyPanda::Impl::refresh_state() {
  RobotState& s = robot_state;
  if (initialized) {
    const SimTK::Vector& q = state.getQ();
    const SimTK::Vector& u = state.getU();
    for (int i = 0; i < kNumJoints; ++i) {
      s.q_rad[i] = q[q_index[i]];
      s.qd_rad_per_s[i] = u[u_index[i]];
    }
  }
  s.time_s = static_cast<double>(ticks) * options.control_period_s;
  nominal.update(s.q_rad, s.qd_rad_per_s);
  s.p_WE_m = nominal.X_WE().translation();
  s.Q_WE = Eigen::Quaterniond(nominal.X_WE().linear());
  s.V_WE = nominal.J_WE() * s.qd_rad_per_s;
}

void SimbodyPanda::Impl::check_divergence() const {
  const SimTK::Vector& u = state.getU();
  double joint_speed = 0.0;
  double body_speed = 0.0;
  bool finite = robot_state.q_rad.allFinite();
  for (int i = 0; i < u.size(); ++i) {
    finite = finite && std::isfinite(u[i]);
    double& speed = i < kNumJoints ? joint_speed : body_speed;  // the arm's u come first
    speed = std::max(speed, std::abs(u[i]));
  }
  if (finite && joint_speed <= options.divergence_joint_speed_rad_per_s &&
      body_speed <= options.divergence_body_speed) {
    return;
  }
  const std::string what = !finite ? std::string("non-finite state")
                           : joint_speed > options.divergence_joint_speed_rad_per_s
                               ? ::ilosa::detail::concat("a joint speed of ", joint_speed, " rad/s")
                               : ::ilosa::detail::concat("a scene body speed of ", body_speed);
  throw NumericalError(::ilosa::detail::concat(
      "simbody panda: the simulation diverged at t = ", robot_state.time_s, " s (", what,
      "); raise options.substeps or soften the contact (stiffness_pa)"));
}

void SimbodyPanda::Impl::tick(const PolicyCallback& policy) {
  if (policy && ticks % options.policy_decimation == 0) policy(robot_state, owner);
  const Clock::time_point t0 = timing_enabled ? Clock::now() : Clock::time_point{};

  const RobotState& s = robot_state;
  RobotModel* model = &nominal;
  if (options.controller_model == ControllerModel::kSimbody) {
    arm_model->update(s.q_rad, s.qd_rad_per_s);
    model = arm_model.get();
  }
  const Clock::time_point t1 = timing_enabled ? Clock::now() : Clock::time_point{};
  Vector7d tau = Vector7d::Zero();
  const bool braked = reflex.has_value();
  const bool motors_on = options.controller_enabled && !braked;
  if (motors_on) tau = controller.compute(*model, s.q_rad, s.qd_rad_per_s).tau_total_nm;
  Vector6d F_ext = Vector6d::Zero();
  for (const auto& source : wrench_sources) F_ext += source->wrench(s);
  require(
      F_ext.allFinite(),
      "simbody panda: an external wrench source returned a non-finite wrench at t = ", s.time_s);
  actuation.tau_motor_nm = tau;
  actuation.F_ext_W = F_ext;
  previous_tau_d_nm = robot_state.tau_J_d_nm;
  robot_state.tau_J_d_nm = motors_on ? controller.output().tau_d_nm : Vector7d::Zero();
  robot_state.tau_J_nm = tau;
  robot_state.F_ext_WE = F_ext;
  robot_state.has_external_wrench = true;
  const Clock::time_point t2 = timing_enabled ? Clock::now() : Clock::time_point{};

  const double h = options.control_period_s / options.substeps;
  sample_external_torques = true;  // at the tick's first step, as the robot samples at 1 kHz
  for (int k = 0; k < options.substeps; ++k) {
    step_dynamics(h);
    if (reflex) hold_on_brakes();
  }
  ++ticks;
  state.setTime(static_cast<double>(ticks) * options.control_period_s);

  const double step = options.gripper_speed_m_per_s * options.control_period_s;
  double& width = robot_state.gripper_width_m;
  width += std::clamp(gripper_target_m - width, -step, step);

  const Clock::time_point t3 = timing_enabled ? Clock::now() : Clock::time_point{};
  refresh_state();
  if (braked) {
    motion_peaks.restart_from(robot_state);  // the brakes' stop is not a motion of the arm
  } else {
    motion_peaks.add(params, robot_state, options.control_period_s);
  }
  robot_state.tau_ext_nm = tau_ext_sampled_nm;
  robot_state.F_ext_hat_WE = wrench_at_tcp(nominal.J_WE(), tau_ext_sampled_nm);
  check_divergence();
  if (!reflex && options.reflexes == ReflexMode::kFranka) check_reflexes();
  if (timing_enabled) {
    const Clock::time_point t4 = Clock::now();
    timing.model_s += std::chrono::duration<double>(t1 - t0).count() +
                      std::chrono::duration<double>(t4 - t3).count();
    timing.controller_s += std::chrono::duration<double>(t2 - t1).count();
    ++timing.ticks;
  }
}

void SimbodyPanda::Impl::check_reflexes() {
  reflex = check_reflex_limits(params, options.cartesian_limits, options.collision_thresholds,
                               robot_state, previous_tau_d_nm, options.control_period_s);
  if (!reflex) return;
  // The motion is aborted where it is: the brakes hold the joints from the next step on.
  braked_q_rad = robot_state.q_rad;
}

void SimbodyPanda::Impl::measure_external_torques() {
  // Every body force of the realized state except gravity is a contact or the TCP wrench: the
  // table, the scene's forces and compliant contact, the hand. Mapped to the arm's joints they
  // are the torques the robot's joint sensors would see beyond its own model (a held object's
  // weight is left out, like a payload configured on the robot).
  body_forces = system.getRigidBodyForces(state, SimTK::Stage::Dynamics);
  if (gravity_force) body_forces -= gravity_force->getBodyForces(state);
  matter.multiplyBySystemJacobianTranspose(state, body_forces, generalized_forces);
  for (int i = 0; i < kNumJoints; ++i) tau_ext_sampled_nm[i] = generalized_forces[u_index[i]];
}

Vector6d SimbodyPanda::Impl::wrench_at_tcp(const Jacobian& J, const Vector7d& tau_ext) {
  // τ = Jᵀ F solved for F in the least-squares sense. The damping is far below J Jᵀ's
  // eigenvalues in the workspace (1e-2 and up; the estimate is then exact to 1e-4), and keeps a
  // near-singular arm from reporting a huge wrench for a small torque.
  constexpr double kDamping = 1e-6;
  const Matrix6d JJt = J * J.transpose() + kDamping * Matrix6d::Identity();
  return JJt.ldlt().solve(J * tau_ext);
}

void SimbodyPanda::Impl::hold_on_brakes() {
  SimTK::Vector& q = state.updQ();
  SimTK::Vector& u = state.updU();
  for (int i = 0; i < kNumJoints; ++i) {
    q[q_index[i]] = braked_q_rad[i];
    u[u_index[i]] = 0.0;
  }
}

// ---- SimbodyPanda --------------------------------------------------------------------------

SimbodyPanda::SimbodyPanda(const SimbodyPandaOptions& options)
    : impl_(std::make_unique<Impl>(*this, options)) {}

SimbodyPanda::~SimbodyPanda() = default;

const RobotState& SimbodyPanda::state() const {
  impl_->ensure_initialized();
  return impl_->robot_state;
}

void SimbodyPanda::set_command(const ImpedanceCommand& command) {
  impl_->controller.set_command(command);
}

const ImpedanceCommand& SimbodyPanda::command() const { return impl_->controller.command(); }

void SimbodyPanda::set_mode(ControlMode mode) { impl_->controller.set_mode(mode); }

ControlMode SimbodyPanda::mode() const { return impl_->controller.mode(); }

void SimbodyPanda::set_gripper_width(double width_m) {
  require(std::isfinite(width_m) && width_m >= 0.0 && width_m <= 0.08,
          "simbody panda: gripper width must be in [0, 0.08] m, got ", width_m);
  impl_->gripper_target_m = width_m;
}

void SimbodyPanda::run(double duration_s, const PolicyCallback& policy) {
  require(std::isfinite(duration_s) && duration_s >= 0.0,
          "simbody panda: run duration must be >= 0 s, got ", duration_s);
  run_ticks(std::lround(duration_s / impl_->options.control_period_s), policy);
}

void SimbodyPanda::run_ticks(long ticks, const PolicyCallback& policy) {
  require(ticks >= 0, "simbody panda: tick count must be >= 0, got ", ticks);
  impl_->ensure_initialized();
  for (long k = 0; k < ticks; ++k) impl_->tick(policy);
}

double SimbodyPanda::control_period_s() const { return impl_->options.control_period_s; }

double SimbodyPanda::policy_period_s() const {
  return impl_->options.control_period_s * impl_->options.policy_decimation;
}

void SimbodyPanda::add_tcp_wrench_source(std::shared_ptr<TcpWrenchSource> source) {
  require(source != nullptr, "simbody panda: the TCP wrench source is null");
  impl_->wrench_sources.push_back(std::move(source));
}

void SimbodyPanda::clear_tcp_wrench_sources() { impl_->wrench_sources.clear(); }

void SimbodyPanda::set_joint_state(const Vector7d& q_rad, const Vector7d& qd_rad_per_s) {
  require(q_rad.allFinite() && qd_rad_per_s.allFinite(),
          "simbody panda: set_joint_state needs finite q and qd");
  Impl& m = *impl_;
  m.robot_state.q_rad = q_rad;
  m.robot_state.qd_rad_per_s = qd_rad_per_s;
  if (m.initialized) {
    for (int i = 0; i < kNumJoints; ++i) {
      m.joints[i].setOneQ(m.state, SimTK::MobilizerQIndex(0), q_rad[i]);
      m.joints[i].setOneU(m.state, SimTK::MobilizerUIndex(0), qd_rad_per_s[i]);
    }
  }
  m.refresh_state();
  m.motion_peaks.restart_from(m.robot_state);
  m.controller.reset(m.controller.command(), Vector7d::Zero());
  m.reflex.reset();
  m.previous_tau_d_nm.setZero();
  m.robot_state.tau_J_d_nm.setZero();
}

void SimbodyPanda::add_held_sphere(const Eigen::Vector3d& p_E_m, double radius_m,
                                   bool collides_with_boxes) {
  Impl& m = *impl_;
  m.require_scene_open("held spheres");
  require(p_E_m.allFinite() && radius_m > 0.0 && radius_m < 0.5,
          "simbody panda: a held sphere needs a finite centre and a radius in (0, 0.5), got ",
          radius_m);
  require(m.options.table.enabled, "simbody panda: a held sphere needs the table (table.enabled)");
  const Eigen::Vector3d p_7 = m.nominal.X_7E() * p_E_m;
  m.table_spheres.push_back(CollisionSphere{kNumJoints, p_7, radius_m, collides_with_boxes});
}

int SimbodyPanda::add_obstacle_box(const ObstacleBox& box) {
  Impl& m = *impl_;
  m.require_scene_open("obstacle boxes");
  box.validate();
  require(m.options.table.enabled,
          "simbody panda: an obstacle box needs the table's spheres (table.enabled)");
  m.obstacle_boxes.push_back(box);
  m.obstacle_forces.push_back(Eigen::Vector3d::Zero());
  return static_cast<int>(m.obstacle_boxes.size()) - 1;
}

Eigen::Vector3d SimbodyPanda::obstacle_force_W(int index) const {
  require(index >= 0 && index < static_cast<int>(impl_->obstacle_forces.size()),
          "simbody panda: no obstacle box ", index);
  return impl_->obstacle_forces[index];
}

int SimbodyPanda::add_body_box(BodyId body, const ObstacleBox& box_B) {
  Impl& m = *impl_;
  m.require_scene_open("body boxes");
  box_B.validate();
  require(m.options.table.enabled,
          "simbody panda: a body box needs the table's spheres (table.enabled)");
  require(body >= 0 && static_cast<std::size_t>(body) < m.scene.bodies.size(),
          "simbody panda: a body box needs a scene body, got id ", body);
  m.body_boxes.push_back(detail::BodyBox{m.scene.mobod(body), box_B});
  m.body_box_forces.push_back(Eigen::Vector3d::Zero());
  return static_cast<int>(m.body_boxes.size()) - 1;
}

Eigen::Vector3d SimbodyPanda::body_box_force_W(int index) const {
  require(index >= 0 && index < static_cast<int>(impl_->body_box_forces.size()),
          "simbody panda: no body box ", index);
  return impl_->body_box_forces[index];
}

const std::optional<Reflex>& SimbodyPanda::reflex() const { return impl_->reflex; }

const MotionPeaks& SimbodyPanda::motion_peaks() const { return impl_->motion_peaks.peaks(); }

void SimbodyPanda::reset_motion_peaks() { impl_->motion_peaks.reset(); }

double SimbodyPanda::total_energy() const {
  impl_->ensure_initialized();
  impl_->system.realize(impl_->state, SimTK::Stage::Dynamics);
  return impl_->system.calcEnergy(impl_->state);
}

double SimbodyPanda::kinetic_energy() const {
  impl_->ensure_initialized();
  impl_->system.realize(impl_->state, SimTK::Stage::Velocity);
  return impl_->system.calcKineticEnergy(impl_->state);
}

RobotModel& SimbodyPanda::simbody_model() {
  impl_->ensure_initialized();
  return *impl_->arm_model;
}

const PandaModel& SimbodyPanda::nominal_model() const { return impl_->nominal; }

const ControllerOutput& SimbodyPanda::controller_output() const {
  return impl_->controller.output();
}

const SimbodyPandaOptions& SimbodyPanda::options() const { return impl_->options; }

const TickTiming& SimbodyPanda::timing() const { return impl_->timing; }

void SimbodyPanda::set_timing_enabled(bool enabled) { impl_->timing_enabled = enabled; }

long SimbodyPanda::tick_count() const { return impl_->ticks; }

}  // namespace ilosa::control
