// The Simbody-side pieces of the arm: the actuation force element and the Simbody model of M, J,
// C and g (a cross-check of PandaModel and the model to use when the scene changes the arm).
#include <cmath>

#include "control/detail/simbody_panda_impl.hpp"

namespace ilosa::control::detail {

Eigen::Isometry3d to_eigen(const SimTK::Transform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = X.R()[r][c];
    out.translation()[r] = X.p()[r];
  }
  return out;
}

SimTK::Transform to_simtk(const Eigen::Isometry3d& X) {
  SimTK::Mat33 R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R[r][c] = X.linear()(r, c);
  }
  // Rotation(Mat33) re-orthonormalises, absorbing rounding in the Eigen rotation.
  return SimTK::Transform(SimTK::Rotation(R), to_simtk(Eigen::Vector3d(X.translation())));
}

SimTK::MassProperties to_simtk(const BodyInertia& body) {
  // Simbody wants the inertia about the body origin.
  const Eigen::Vector3d& c = body.p_com_m;
  const Eigen::Matrix3d I_o =
      body.I_com_kgm2 +
      body.mass_kg * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  const SimTK::Inertia inertia(SimTK::Vec3(I_o(0, 0), I_o(1, 1), I_o(2, 2)),
                               SimTK::Vec3(I_o(0, 1), I_o(0, 2), I_o(1, 2)));
  return SimTK::MassProperties(body.mass_kg, to_simtk(c), inertia);
}

void ActuationForce::calcForce(const SimTK::State& state,
                               SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                               SimTK::Vector_<SimTK::Vec3>& /*particle_forces*/,
                               SimTK::Vector& mobility_forces) const {
  const PandaParameters& p = *inputs_.params;
  const SimTK::Vector& u = state.getU();
  for (int i = 0; i < kNumJoints; ++i) {
    const int k = inputs_.u_index[i];
    double tau = inputs_.tau_motor_nm[i];
    if (inputs_.friction) {
      // Gaz et al.: τ_f is the effort the motor spends; friction acts as −τ_f(q̇).
      const double qd = u[k];
      const double phi1 = p.friction_phi1_nm[i];
      const double phi2 = p.friction_phi2_s_per_rad[i];
      const double phi3 = p.friction_phi3_rad_per_s[i];
      tau -= phi1 / (1.0 + std::exp(-phi2 * (qd + phi3))) - phi1 / (1.0 + std::exp(-phi2 * phi3));
    }
    mobility_forces[k] += tau;
  }
  const Vector6d& F = inputs_.F_ext_W;
  if (F.squaredNorm() > 0.0) {
    const SimTK::MobilizedBody& hand = joints_[kNumJoints - 1];
    hand.applyForceToBodyPoint(state, p_7E_, SimTK::Vec3(F[0], F[1], F[2]), body_forces);
    hand.applyBodyTorque(state, SimTK::Vec3(F[3], F[4], F[5]), body_forces);
  }
}

void TableForce::calcForce(const SimTK::State& state,
                           SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                           SimTK::Vector_<SimTK::Vec3>& /*particle_forces*/,
                           SimTK::Vector& /*mobility_forces*/) const {
  for (Eigen::Vector3d& f : box_forces_) f.setZero();
  for (Eigen::Vector3d& f : body_box_forces_) f.setZero();
  for (const CollisionSphere& sphere : spheres_) {
    const SimTK::MobilizedBody& link = joints_[sphere.link - 1];
    const SimTK::Transform& X_WL = link.getBodyTransform(state);
    const SimTK::Vec3 p_L = to_simtk(sphere.p_L_m);
    const SimTK::Vec3 c_W = X_WL.shiftFrameStationToBase(p_L);
    if (c_W[2] - sphere.radius_m < table_.z_m) {
      const Eigen::Vector3d f =
          table_force_on_sphere(table_, to_eigen(c_W), sphere.radius_m,
                                to_eigen(link.findStationVelocityInGround(state, p_L)));
      const SimTK::Vec3 contact_W = c_W - SimTK::Vec3(0.0, 0.0, sphere.radius_m);
      link.applyForceToBodyPoint(state, X_WL.shiftBaseStationToFrame(contact_W), to_simtk(f),
                                 body_forces);
    }
    if (!sphere.collides_with_boxes) continue;
    for (std::size_t b = 0; b < boxes_.size(); ++b) {
      const Eigen::Vector3d c = to_eigen(c_W);
      const ObstacleBox& box = boxes_[b];
      // The usual case, cheaply: clear of the box grown by the radius.
      if (((c - box.min_W_m).array() < -sphere.radius_m).any() ||
          ((c - box.max_W_m).array() > sphere.radius_m).any())
        continue;
      const SphereContact contact = obstacle_force_on_sphere(
          box, c, sphere.radius_m, to_eigen(link.findStationVelocityInGround(state, p_L)));
      if (contact.f_W.isZero()) continue;
      link.applyForceToBodyPoint(state, X_WL.shiftBaseStationToFrame(to_simtk(contact.p_W)),
                                 to_simtk(contact.f_W), body_forces);
      box_forces_[b] += contact.f_W;
    }
    for (std::size_t b = 0; b < body_boxes_.size(); ++b) {
      // The same contact in the box's body frame, on the sphere's velocity relative to the
      // box's material point at its centre; the box gets the opposite force.
      const BodyBox& body_box = body_boxes_[b];
      const SimTK::Transform& X_WB = body_box.body.getBodyTransform(state);
      const SimTK::Vec3 c_B = X_WB.shiftBaseStationToFrame(c_W);
      const ObstacleBox& box = body_box.box_B;
      const Eigen::Vector3d c = to_eigen(c_B);
      if (((c - box.min_W_m).array() < -sphere.radius_m).any() ||
          ((c - box.max_W_m).array() > sphere.radius_m).any())
        continue;
      const SimTK::Vec3 v_W = link.findStationVelocityInGround(state, p_L) -
                              body_box.body.findStationVelocityInGround(state, c_B);
      const SphereContact contact =
          obstacle_force_on_sphere(box, c, sphere.radius_m, to_eigen(~X_WB.R() * v_W));
      if (contact.f_W.isZero()) continue;
      const SimTK::Vec3 f_W = X_WB.R() * to_simtk(contact.f_W);
      const SimTK::Vec3 p_W = X_WB.shiftFrameStationToBase(to_simtk(contact.p_W));
      link.applyForceToBodyPoint(state, X_WL.shiftBaseStationToFrame(p_W), f_W, body_forces);
      body_box.body.applyForceToBodyPoint(state, to_simtk(contact.p_W), -f_W, body_forces);
      body_box_forces_[b] += to_eigen(f_W);
    }
  }
}

SimbodyArmModel::SimbodyArmModel(const SimTK::MultibodySystem& system,
                                 const std::array<SimTK::MobilizedBody, kNumJoints>& joints,
                                 const SimTK::Transform& X_7E, const SimTK::State& state,
                                 double gravity)
    : system_(system),
      matter_(system.getMatterSubsystem()),
      joints_(joints),
      X_7E_(X_7E),
      state_(state),
      gravity_m_per_s2_(gravity) {
  for (int i = 0; i < kNumJoints; ++i) u_index_[i] = joints_[i].getFirstUIndex(state_);
  // Other bodies at rest: their velocities must not enter the arm's Coriolis terms.
  state_.updU() = 0.0;
}

void SimbodyArmModel::update(const Vector7d& q, const Vector7d& qd) {
  for (int i = 0; i < kNumJoints; ++i) {
    joints_[i].setOneQ(state_, SimTK::MobilizerQIndex(0), q[i]);
    joints_[i].setOneU(state_, SimTK::MobilizerUIndex(0), qd[i]);
  }
  system_.realize(state_, SimTK::Stage::Velocity);
  const SimTK::MobilizedBody& hand = joints_[kNumJoints - 1];
  X_WE_ = to_eigen(hand.getBodyTransform(state_) * X_7E_);

  SimTK::Matrix JF;
  matter_.calcFrameJacobian(state_, hand.getMobilizedBodyIndex(), X_7E_.p(), JF);
  SimTK::Matrix M;
  matter_.calcM(state_, M);
  for (int i = 0; i < kNumJoints; ++i) {
    for (int r = 0; r < 3; ++r) {
      J_WE_(r, i) = JF(3 + r, u_index_[i]);  // Simbody's rows are [ω; v]
      J_WE_(3 + r, i) = JF(r, u_index_[i]);
    }
    for (int j = 0; j < kNumJoints; ++j) M_(i, j) = M(u_index_[i], u_index_[j]);
  }

  const int nu = state_.getNU();
  const int nb = matter_.getNumBodies();
  SimTK::Vector residual;
  const SimTK::Vector_<SimTK::SpatialVec> no_body_forces(nb, SimTK::SpatialVec(SimTK::Vec3(0)));
  matter_.calcResidualForceIgnoringConstraints(state_, SimTK::Vector(nu, 0.0), no_body_forces,
                                               SimTK::Vector(nu, 0.0), residual);
  // Gravity on the arm's bodies as spatial forces at their origins, mapped by Jᵀ.
  SimTK::Vector_<SimTK::SpatialVec> gravity_forces = no_body_forces;
  for (const SimTK::MobilizedBody& body : joints_) {
    const SimTK::MassProperties& mp = body.getBodyMassProperties(state_);
    const SimTK::Vec3 f(0, 0, -mp.getMass() * gravity_m_per_s2_);
    const SimTK::Vec3 r = body.getBodyRotation(state_) * mp.getMassCenter();
    gravity_forces[body.getMobilizedBodyIndex()] = SimTK::SpatialVec(r % f, f);
  }
  SimTK::Vector generalized_gravity;
  matter_.multiplyBySystemJacobianTranspose(state_, gravity_forces, generalized_gravity);
  for (int i = 0; i < kNumJoints; ++i) {
    coriolis_[i] = residual[u_index_[i]];
    gravity_[i] = -generalized_gravity[u_index_[i]];
  }
}

}  // namespace ilosa::control::detail
