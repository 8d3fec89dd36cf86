#include "control/panda_model.hpp"

#include <cmath>

#include "common/errors.hpp"

namespace ilosa::control {
namespace {

Eigen::Matrix3d parallel_axis(double mass, const Eigen::Vector3d& d) {
  return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

Eigen::Matrix3d rot_x(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

}  // namespace

BodyInertia combine_bodies(const BodyInertia& a, const BodyInertia& b) {
  BodyInertia out;
  out.mass_kg = a.mass_kg + b.mass_kg;
  ILOSA_DEMAND(out.mass_kg > 0.0);
  out.p_com_m = (a.mass_kg * a.p_com_m + b.mass_kg * b.p_com_m) / out.mass_kg;
  out.I_com_kgm2 = a.I_com_kgm2 + parallel_axis(a.mass_kg, a.p_com_m - out.p_com_m) + b.I_com_kgm2 +
                   parallel_axis(b.mass_kg, b.p_com_m - out.p_com_m);
  return out;
}

BodyInertia transform_body(const BodyInertia& body_B, const Eigen::Isometry3d& X_AB) {
  BodyInertia out;
  out.mass_kg = body_B.mass_kg;
  out.p_com_m = X_AB * body_B.p_com_m;
  out.I_com_kgm2 = X_AB.linear() * body_B.I_com_kgm2 * X_AB.linear().transpose();
  return out;
}

PandaModel::PandaModel(const PandaParameters& params) : params_(params) {
  for (int i = 0; i < kNumJoints; ++i) {
    X_parent_joint_[i] = Eigen::Isometry3d::Identity();
    X_parent_joint_[i].translation() = params_.joint_xyz_m[i];
    X_parent_joint_[i].linear() = rot_x(params_.joint_roll_rad[i]);
    bodies_[i] = params_.links[i];
  }
  bodies_[kNumJoints - 1] = link7_with_hand();
  X_7E_ = X_7E();
  update(params_.q_start_rad, Vector7d::Zero());
}

Eigen::Isometry3d PandaModel::X_7E() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(0, 0, params_.flange_offset_m));
  X.rotate(Eigen::AngleAxisd(params_.hand_yaw_rad, Eigen::Vector3d::UnitZ()));
  X.translate(Eigen::Vector3d(0, 0, params_.tcp_offset_m));
  return X;
}

BodyInertia PandaModel::link7_with_hand() const {
  Eigen::Isometry3d X_7F = Eigen::Isometry3d::Identity();
  X_7F.translation() = Eigen::Vector3d(0, 0, params_.flange_offset_m);
  return combine_bodies(params_.links[kNumJoints - 1], transform_body(params_.hand, X_7F));
}

void PandaModel::compute_kinematics(const Vector7d& q, Kinematics& kin) const {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumJoints; ++i) {
    p += R * X_parent_joint_[i].translation();
    const double c = std::cos(q[i]);
    const double s = std::sin(q[i]);
    Eigen::Matrix3d Rz;
    Rz << c, -s, 0, s, c, 0, 0, 0, 1;
    R = R * X_parent_joint_[i].linear() * Rz;
    kin.X_Wi[i].linear() = R;
    kin.X_Wi[i].translation() = p;
    kin.X_Wi[i].makeAffine();
    kin.p_Wc[i] = p + R * bodies_[i].p_com_m;
    kin.I_Wc[i] = R * bodies_[i].I_com_kgm2 * R.transpose();
  }
  kin.X_WE = kin.X_Wi[kNumJoints - 1] * X_7E_;
}

Jacobian PandaModel::jacobian_of(const Kinematics& kin) const {
  Jacobian J;
  const Eigen::Vector3d p_WE = kin.X_WE.translation();
  for (int j = 0; j < kNumJoints; ++j) {
    const Eigen::Vector3d z = kin.X_Wi[j].linear().col(2);
    J.block<3, 1>(0, j) = z.cross(p_WE - kin.X_Wi[j].translation());
    J.block<3, 1>(3, j) = z;
  }
  return J;
}

void PandaModel::mass_and_gravity(const Kinematics& kin, Matrix7d& M, Vector7d& g) const {
  M.setZero();
  g.setZero();
  Eigen::Matrix<double, 3, kNumJoints> Jv, Jw;
  for (int i = 0; i < kNumJoints; ++i) {
    Jv.setZero();
    Jw.setZero();
    for (int j = 0; j <= i; ++j) {
      const Eigen::Vector3d z = kin.X_Wi[j].linear().col(2);
      Jv.col(j) = z.cross(kin.p_Wc[i] - kin.X_Wi[j].translation());
      Jw.col(j) = z;
    }
    const double m = bodies_[i].mass_kg;
    M.noalias() += m * Jv.transpose() * Jv;
    M.noalias() += Jw.transpose() * kin.I_Wc[i] * Jw;
    // τ holding body i still: −Jvᵀ (m g_W) with g_W = (0, 0, −g).
    g.noalias() += (m * params_.gravity_m_per_s2) * Jv.row(2).transpose();
  }
}

Vector7d PandaModel::rnea(const Kinematics& kin, const Vector7d& qd, const Vector7d& qdd,
                          bool with_gravity) const {
  std::array<Eigen::Vector3d, kNumJoints> F, N;
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  Eigen::Vector3d alpha = Eigen::Vector3d::Zero();
  // Gravity enters as an upward acceleration of the base.
  Eigen::Vector3d a(0, 0, with_gravity ? params_.gravity_m_per_s2 : 0.0);
  Eigen::Vector3d p_prev = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumJoints; ++i) {
    const Eigen::Vector3d p = kin.X_Wi[i].translation();
    const Eigen::Vector3d z = kin.X_Wi[i].linear().col(2);
    const Eigen::Vector3d r = p - p_prev;
    a += alpha.cross(r) + w.cross(w.cross(r));
    const Eigen::Vector3d w_joint = z * qd[i];
    alpha += z * qdd[i] + w.cross(w_joint);
    w += w_joint;
    const Eigen::Vector3d c = kin.p_Wc[i] - p;
    const Eigen::Vector3d a_c = a + alpha.cross(c) + w.cross(w.cross(c));
    F[i] = bodies_[i].mass_kg * a_c;
    N[i] = kin.I_Wc[i] * alpha + w.cross(kin.I_Wc[i] * w);
    p_prev = p;
  }
  Vector7d tau;
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  // moment about the child's origin
  for (int i = kNumJoints - 1; i >= 0; --i) {
    const Eigen::Vector3d p = kin.X_Wi[i].translation();
    if (i + 1 < kNumJoints) n += (kin.X_Wi[i + 1].translation() - p).cross(f);
    n += N[i] + (kin.p_Wc[i] - p).cross(F[i]);
    f += F[i];
    tau[i] = kin.X_Wi[i].linear().col(2).dot(n);
  }
  return tau;
}

void PandaModel::update(const Vector7d& q, const Vector7d& qd) {
  compute_kinematics(q, kin_);
  X_WE_ = kin_.X_WE;
  J_WE_ = jacobian_of(kin_);
  coriolis_ = rnea(kin_, qd, Vector7d::Zero(), false);
  // g_j = g · [z_j × (Σ_{i≥j} m_i c_i − M_j p_j)]_z, M_j the mass beyond joint j: O(n).
  Eigen::Vector3d moment_sum = Eigen::Vector3d::Zero();
  double mass_sum = 0.0;
  for (int j = kNumJoints - 1; j >= 0; --j) {
    moment_sum += bodies_[j].mass_kg * kin_.p_Wc[j];
    mass_sum += bodies_[j].mass_kg;
    const Eigen::Vector3d z = kin_.X_Wi[j].linear().col(2);
    gravity_[j] =
        params_.gravity_m_per_s2 * z.cross(moment_sum - mass_sum * kin_.X_Wi[j].translation()).z();
  }
  M_valid_ = false;
}

const Matrix7d& PandaModel::mass_matrix() const {
  if (!M_valid_) {
    Vector7d g;
    mass_and_gravity(kin_, M_, g);
    M_valid_ = true;
  }
  return M_;
}

const Eigen::Isometry3d& PandaModel::X_W_link(int i) const {
  ILOSA_DEMAND(i >= 1 && i <= kNumJoints);
  return kin_.X_Wi[i - 1];
}

Vector7d PandaModel::inverse_dynamics(const Vector7d& q, const Vector7d& qd, const Vector7d& qdd,
                                      bool with_gravity) const {
  Kinematics kin;
  compute_kinematics(q, kin);
  return rnea(kin, qd, qdd, with_gravity);
}

Eigen::Isometry3d PandaModel::forward_kinematics(const Vector7d& q) const {
  Kinematics kin;
  compute_kinematics(q, kin);
  return kin.X_WE;
}

Jacobian PandaModel::jacobian(const Vector7d& q) const {
  Kinematics kin;
  compute_kinematics(q, kin);
  return jacobian_of(kin);
}

Matrix7d PandaModel::mass_matrix_at(const Vector7d& q) const {
  Kinematics kin;
  compute_kinematics(q, kin);
  Matrix7d M;
  Vector7d g;
  mass_and_gravity(kin, M, g);
  return M;
}

}  // namespace ilosa::control
