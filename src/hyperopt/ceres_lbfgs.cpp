#include "hyperopt/ceres_lbfgs.hpp"

#include <chrono>
#include <string>

#include <ceres/first_order_function.h>
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/iteration_callback.h>
#include <ceres/types.h>

#include "common/errors.hpp"
#include "hyperopt/evaluation_tracker.hpp"
#include "hyperopt/logistic_box.hpp"

namespace ilosa::hyperopt {
namespace {

bool starts_with(const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; }

// f(x(z)) and its chain-rule gradient ∂f/∂z = ∂f/∂x ⊙ dx/dz, for Ceres.
class BoxedFunction final : public ceres::FirstOrderFunction {
 public:
  BoxedFunction(EvaluationTracker& tracker, const LogisticBox& box)
      : tracker_(tracker),
        box_(box),
        x_(box.dimension()),
        gradient_x_(box.dimension()),
        dx_dz_(box.dimension()) {}

  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    const Eigen::Map<const Eigen::VectorXd> z(parameters, box_.dimension());
    box_.to_box(z, x_);
    double value = 0;
    // Refused and infeasible both read as a failed evaluation: the line search backs off.
    if (tracker_.evaluate(x_.data(), &value, gradient_x_.data()) !=
        EvaluationTracker::Outcome::feasible) {
      return false;
    }
    *cost = value;
    if (gradient != nullptr) {
      box_.derivative(z, dx_dz_);
      Eigen::Map<Eigen::VectorXd>(gradient, box_.dimension()) = gradient_x_.cwiseProduct(dx_dz_);
    }
    return true;
  }

  int NumParameters() const override { return box_.dimension(); }

 private:
  EvaluationTracker& tracker_;
  const LogisticBox& box_;
  // Scratch buffers; Ceres's interface makes Evaluate const.
  mutable Eigen::VectorXd x_, gradient_x_, dx_dz_;
};

// Ends the run at an iteration boundary once the tracker asks for a stop.
class StopCallback final : public ceres::IterationCallback {
 public:
  explicit StopCallback(const EvaluationTracker& tracker) : tracker_(tracker) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    switch (tracker_.stop_reason()) {
      case EvaluationTracker::StopReason::none:
        return ceres::SOLVER_CONTINUE;
      case EvaluationTracker::StopReason::exception:
        return ceres::SOLVER_ABORT;
      case EvaluationTracker::StopReason::gradient_tolerance:
      case EvaluationTracker::StopReason::max_evaluations:
        break;
    }
    return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }

 private:
  const EvaluationTracker& tracker_;
};

class CeresLbfgs final : public Optimizer {
 public:
  explicit CeresLbfgs(const OptimizerOptions& options) : options_(options) { options_.validate(); }

  std::string name() const override { return kCeresLbfgsName; }
  const OptimizerOptions& options() const override { return options_; }

  OptimizationSummary minimize(Objective& f, const Bounds& bounds,
                               const Eigen::VectorXd& x0) const override {
    validate_problem(f, bounds, x0);
    const auto started = std::chrono::steady_clock::now();
    const LogisticBox box(bounds);
    Eigen::VectorXd z = box.from_box(x0);
    // The solver starts from x(z0), which differs from x0 by rounding, or by the start margin
    // when x0 is next to a bound; that is the point evaluated and reported as initial_value.
    const Eigen::VectorXd x_start = box.to_box(z);
    EvaluationTracker tracker(f, bounds, options_);
    Status status = Status::failure;
    std::string message;
    int iterations = 0;
    if (const auto early = tracker.start(x_start)) {
      status = *early;
      message = *early == Status::infeasible_start ? "ilosa: the objective is not finite at x0"
                                                   : tracker.stop_message();
    } else {
      StopCallback stop(tracker);
      ceres::GradientProblemSolver::Summary summary;
      // GradientProblem takes ownership of the function.
      const ceres::GradientProblem problem(new BoxedFunction(tracker, box));
      ceres::Solve(solver_options(&stop), problem, z.data(), &summary);
      tracker.rethrow_if_failed();
      iterations = summary.iterations.empty() ? 0 : static_cast<int>(summary.iterations.size()) - 1;
      status = status_from_ceres_termination(summary.termination_type, summary.message);
      message = "Ceres: " + summary.message;
      // Ceres declares "parameter tolerance reached" also when its line search settled on a
      // zero step, e.g. against a wall of failed evaluations: that is a failed line search.
      if (status == Status::converged_parameter_tolerance && !summary.iterations.empty() &&
          summary.iterations.back().step_norm == 0) {
        status = Status::line_search_failed;
        message += "; ilosa: the last step was zero, the line search found no better point";
      }
      if (const auto ours =
              tracker.overriding_status(summary.termination_type == ceres::USER_SUCCESS)) {
        status = *ours;
        message += "; " + tracker.stop_message();
      }
    }
    OptimizationSummary s = tracker.summary(x_start);
    // Ceres's own gradient test sees an exactly zero ∂f/∂z also where σ has saturated at a
    // bound while ∂f/∂x still points inside: that is a rounding limit, not convergence.
    if (status == Status::converged_gradient_tolerance &&
        s.projected_gradient_norm > options_.gradient_tolerance) {
      status = Status::roundoff_limited;
      message +=
          "; ilosa: the bound transform saturated (dx/dz rounds to 0) with projected "
          "gradient norm " +
          std::to_string(s.projected_gradient_norm);
    }
    s.optimizer = name();
    s.status = status;
    s.message = message;
    s.iterations = iterations;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return s;
  }

 private:
  ceres::GradientProblemSolver::Options solver_options(ceres::IterationCallback* stop) const {
    ceres::GradientProblemSolver::Options o;
    o.line_search_direction_type = ceres::LBFGS;
    o.line_search_type = ceres::WOLFE;  // L-BFGS needs the curvature condition
    o.max_lbfgs_rank = options_.lbfgs_memory;
    // Every iteration costs at least one evaluation, so the evaluation budget binds first.
    o.max_num_iterations = options_.max_evaluations;
    o.max_solver_time_in_seconds = options_.max_seconds;
    o.function_tolerance = options_.relative_function_tolerance;
    o.parameter_tolerance = options_.relative_parameter_tolerance;
    o.gradient_tolerance = 0;  // ilosa applies its own test, in x
    o.logging_type = ceres::SILENT;
    o.minimizer_progress_to_stdout = false;
    o.callbacks.push_back(stop);
    return o;
  }

  OptimizerOptions options_;
};

}  // namespace

std::unique_ptr<Optimizer> make_ceres_lbfgs(const OptimizerOptions& options) {
  return std::make_unique<CeresLbfgs>(options);
}

Status status_from_ceres_termination(int termination_type, const std::string& message) {
  switch (termination_type) {
    case ceres::CONVERGENCE:
      // The line-search minimiser names its test in the message's first words.
      if (starts_with(message, "Function tolerance")) return Status::converged_function_tolerance;
      if (starts_with(message, "Parameter tolerance")) {
        return Status::converged_parameter_tolerance;
      }
      if (starts_with(message, "Gradient tolerance")) return Status::converged_gradient_tolerance;
      return Status::converged;
    case ceres::NO_CONVERGENCE:
      // max_num_iterations is max_evaluations, so hitting it means the budget is spent.
      if (message.find("time") != std::string::npos) return Status::max_time;
      return Status::max_evaluations;
    case ceres::FAILURE:
      return Status::line_search_failed;
    case ceres::USER_SUCCESS:
      return Status::forced_stop;
    case ceres::USER_FAILURE:
    default:
      return Status::failure;
  }
}

}  // namespace ilosa::hyperopt
