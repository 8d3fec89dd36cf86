#include "tasks/start_pose.hpp"

#include <Eigen/Dense>

#include "common/errors.hpp"
#include "control/panda_model.hpp"

namespace ilosa::tasks {

control::Vector7d joint_configuration_for(const Eigen::Vector3d& p_WE_m,
                                          const Eigen::Quaterniond& Q_WE,
                                          const control::Vector7d& q_seed) {
  require(p_WE_m.allFinite() && Q_WE.coeffs().allFinite() && Q_WE.norm() > 0.5,
          "start pose: the TCP pose must be finite with a unit quaternion");
  const control::PandaModel model;
  const control::PandaParameters& params = model.parameters();
  const Eigen::Quaterniond Q_target = Q_WE.normalized();
  control::Vector7d q = q_seed;
  const double lambda = 0.05;  // damping of the pseudo-inverse near singularities
  for (int iteration = 0; iteration < 500; ++iteration) {
    const Eigen::Isometry3d X = model.forward_kinematics(q);
    control::Vector6d e;
    e.head<3>() = p_WE_m - X.translation();
    const Eigen::AngleAxisd R_err(Q_target * Eigen::Quaterniond(X.linear()).inverse());
    e.tail<3>() = R_err.angle() * R_err.axis();
    if (e.head<3>().norm() < 1e-5 && e.tail<3>().norm() < 1e-4) {
      return q;
    }
    const control::Jacobian J = model.jacobian(q);
    const Eigen::Matrix<double, 6, 6> JJt =
        J * J.transpose() + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, 7, 6> J_pinv =
        J.transpose() * JJt.ldlt().solve(Eigen::Matrix<double, 6, 6>::Identity());
    // The null-space projector from the exact pseudo-inverse: built from the damped one it leaks
    // the pull towards the seed into the task space and the error stalls at ~0.1 mm.
    const Eigen::Matrix<double, 7, 6> J_exact = J.completeOrthogonalDecomposition().pseudoInverse();
    const control::Matrix7d N = control::Matrix7d::Identity() - J_exact * J;
    control::Vector7d step = J_pinv * e + N * (0.1 * (q_seed - q));
    const double norm = step.norm();
    if (norm > 0.2) step *= 0.2 / norm;  // small steps keep the linearisation valid
    // Stay clear of the controller's limit springs (0.1 rad from each limit).
    const control::Vector7d margin = control::Vector7d::Constant(0.15);
    q = (q + step).cwiseMax(params.q_min_rad + margin).cwiseMin(params.q_max_rad - margin);
  }
  throw InvalidInput(detail::concat("start pose: no joint configuration reaches the TCP at (",
                                    p_WE_m.x(), ", ", p_WE_m.y(), ", ", p_WE_m.z(),
                                    ") m with the given orientation (out of reach or at a limit)"));
}

}  // namespace ilosa::tasks
