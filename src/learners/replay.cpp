#include "learners/replay.hpp"

#include <cmath>

#include "common/errors.hpp"

namespace ilosa::learners {

CsvTable replay_events(IlosaLearner& learner, const CsvTable& events) {
  require(learner.trained(), "replay: the learner is not trained");
  const Eigen::MatrixXd e = events.columns({"t", "x", "y", "z", "ux", "uy", "uz", "goal"});
  Eigen::MatrixXd out(e.rows(), 13);
  Command command = learner.make_command();
  Eigen::Vector4d orientation = learner.sample_orientation(0);
  for (Eigen::Index i = 0; i < e.rows(); ++i) {
    const double goal = e(i, 7);
    require(goal == 0 || goal == 1, "replay: events row ", i, ": goal must be 0 or 1, got ", goal);
    const Eigen::Vector3d x = e.row(i).segment<3>(1).transpose();
    const Eigen::Vector3d u = e.row(i).segment<3>(4).transpose();
    require((u.array().abs() <= 1).all(), "replay: events row ", i,
            ": the input u must be in [-1, 1], got (", u(0), ", ", u(1), ", ", u(2), ")");
    learner.command(x, orientation, command);
    orientation = command.orientation;
    const CorrectionResult result = learner.correct(x, u, goal == 1);
    out.row(i) << e(i, 0), command.attractor_distance_m.transpose(),
        command.stiffness_n_per_m.transpose(), command.variance,
        command.stabilizing_force_n.transpose(), static_cast<double>(learner.size()),
        result.modified_existing ? 1.0 : 0.0;
  }
  return CsvTable(
      {"t", "ax", "ay", "az", "kx", "ky", "kz", "var", "fx", "fy", "fz", "n_data", "modified"},
      out);
}

}  // namespace ilosa::learners
