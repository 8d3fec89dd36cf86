#include "hyperopt/nlopt_lbfgs.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <new>
#include <string>
#include <type_traits>

#include <nlopt.h>

#include "common/errors.hpp"
#include "hyperopt/evaluation_tracker.hpp"

namespace ilosa::hyperopt {
namespace {

struct NloptDeleter {
  void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};
using NloptHandle = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, NloptDeleter>;

// What the C callback needs; lives on minimize()'s stack for the duration of nlopt_optimize.
struct CallbackData {
  EvaluationTracker* tracker;
  nlopt_opt opt;
};

double callback(unsigned n, const double* x, double* gradient, void* data) {
  auto& d = *static_cast<CallbackData*>(data);
  double value = 0;
  const auto outcome = d.tracker->evaluate(x, &value, gradient);
  // A stop requested by the tracker (gradient test, budget, exception) ends NLopt's run at its
  // next check, after the current line search; until then the tracker refuses every call.
  if (d.tracker->stop_requested() || outcome == EvaluationTracker::Outcome::refused) {
    nlopt_force_stop(d.opt);
  }
  if (outcome == EvaluationTracker::Outcome::feasible) return value;
  // Infeasible or refused: +inf (never NaN) with a zero gradient. Luksan's line search bisects
  // the step whenever f >= 1e20 and never accepts such a point (see nlopt_lbfgs.hpp).
  if (gradient != nullptr) Eigen::Map<Eigen::VectorXd>(gradient, n).setZero();
  return std::numeric_limits<double>::infinity();
}

void check(nlopt_result result, const char* call) {
  // Only fails for arguments ilosa has already validated, i.e. on a bug in this file.
  if (result < 0) detail::demand_failed(call, __FILE__, __LINE__);
}

std::string result_name(int code) {
  const char* name = nlopt_result_to_string(static_cast<nlopt_result>(code));
  return name != nullptr ? name : "unknown code " + std::to_string(code);
}

class NloptLbfgs final : public Optimizer {
 public:
  explicit NloptLbfgs(const OptimizerOptions& options) : options_(options) { options_.validate(); }

  std::string name() const override { return kNloptLbfgsName; }
  const OptimizerOptions& options() const override { return options_; }

  OptimizationSummary minimize(Objective& f, const Bounds& bounds,
                               const Eigen::VectorXd& x0) const override {
    validate_problem(f, bounds, x0);
    const auto started = std::chrono::steady_clock::now();
    EvaluationTracker tracker(f, bounds, options_);
    Status status = Status::failure;
    std::string message;
    if (const auto early = tracker.start(x0)) {
      status = *early;
      message = *early == Status::infeasible_start ? "ilosa: the objective is not finite at x0"
                                                   : tracker.stop_message();
    } else {
      const int code = run(tracker, bounds, x0);
      tracker.rethrow_if_failed();
      status = status_from_nlopt_result(code);
      message = "NLopt: " + result_name(code);
      // ilosa's own stops reach NLopt as a forced stop, which its line search only sees after
      // the step; name the real reason.
      if (const auto ours = tracker.overriding_status(code == NLOPT_FORCED_STOP)) {
        status = *ours;
        message += "; " + tracker.stop_message();
      }
    }
    OptimizationSummary s = tracker.summary(x0);
    s.optimizer = name();
    s.status = status;
    s.message = message;
    s.iterations = -1;  // NLopt does not report iterations.
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return s;
  }

 private:
  // Runs nlopt_optimize from x0 and returns its result code.
  int run(EvaluationTracker& tracker, const Bounds& bounds, const Eigen::VectorXd& x0) const {
    const auto n = static_cast<unsigned>(x0.size());
    NloptHandle opt(nlopt_create(NLOPT_LD_LBFGS, n));
    if (!opt) throw std::bad_alloc();
    CallbackData data{&tracker, opt.get()};
    check(nlopt_set_min_objective(opt.get(), &callback, &data), "nlopt_set_min_objective");
    check(nlopt_set_lower_bounds(opt.get(), bounds.lower.data()), "nlopt_set_lower_bounds");
    check(nlopt_set_upper_bounds(opt.get(), bounds.upper.data()), "nlopt_set_upper_bounds");
    check(nlopt_set_maxeval(opt.get(), options_.max_evaluations), "nlopt_set_maxeval");
    check(nlopt_set_ftol_rel(opt.get(), options_.relative_function_tolerance),
          "nlopt_set_ftol_rel");
    check(nlopt_set_xtol_rel(opt.get(), options_.relative_parameter_tolerance),
          "nlopt_set_xtol_rel");
    check(nlopt_set_vector_storage(opt.get(), static_cast<unsigned>(options_.lbfgs_memory)),
          "nlopt_set_vector_storage");
    // NLopt reads maxtime <= 0 as "no limit".
    const double maxtime = std::isfinite(options_.max_seconds) ? options_.max_seconds : 0.0;
    check(nlopt_set_maxtime(opt.get(), maxtime), "nlopt_set_maxtime");
    Eigen::VectorXd x = x0;
    double value = 0;
    return nlopt_optimize(opt.get(), x.data(), &value);
  }

  OptimizerOptions options_;
};

}  // namespace

std::unique_ptr<Optimizer> make_nlopt_lbfgs(const OptimizerOptions& options) {
  return std::make_unique<NloptLbfgs>(options);
}

Status status_from_nlopt_result(int code) {
  switch (code) {
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:  // ilosa sets no stopval; kept for completeness
      return Status::converged;
    case NLOPT_FTOL_REACHED:
      return Status::converged_function_tolerance;
    case NLOPT_XTOL_REACHED:
      return Status::converged_parameter_tolerance;
    case NLOPT_MAXEVAL_REACHED:
      return Status::max_evaluations;
    case NLOPT_MAXTIME_REACHED:
      return Status::max_time;
    case NLOPT_ROUNDOFF_LIMITED:
      return Status::roundoff_limited;
    case NLOPT_FORCED_STOP:
      return Status::forced_stop;
    case NLOPT_INVALID_ARGS:
      return Status::invalid_input;
    case NLOPT_FAILURE:
      // NLopt's L-BFGS wrapper returns it for every negative ITERM of Luksan's PLIS, i.e. when
      // the line search, or the steepest-descent restart after it, found no acceptable step.
      return Status::line_search_failed;
    case NLOPT_OUT_OF_MEMORY:
    default:
      return Status::failure;
  }
}

}  // namespace ilosa::hyperopt
