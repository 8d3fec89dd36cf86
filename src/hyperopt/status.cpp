#include "hyperopt/status.hpp"

#include <array>
#include <ostream>
#include <utility>

#include "common/errors.hpp"

namespace ilosa::hyperopt {
namespace {

// One table keeps the enum, the names and all_statuses() from drifting apart.
constexpr std::array<std::pair<Status, const char*>, 12> kNames = {{
    {Status::converged_function_tolerance, "converged_function_tolerance"},
    {Status::converged_parameter_tolerance, "converged_parameter_tolerance"},
    {Status::converged_gradient_tolerance, "converged_gradient_tolerance"},
    {Status::converged, "converged"},
    {Status::max_evaluations, "max_evaluations"},
    {Status::max_time, "max_time"},
    {Status::roundoff_limited, "roundoff_limited"},
    {Status::line_search_failed, "line_search_failed"},
    {Status::infeasible_start, "infeasible_start"},
    {Status::forced_stop, "forced_stop"},
    {Status::failure, "failure"},
    {Status::invalid_input, "invalid_input"},
}};

}  // namespace

const std::vector<Status>& all_statuses() {
  static const std::vector<Status> statuses = [] {
    std::vector<Status> out;
    for (const auto& entry : kNames) out.push_back(entry.first);
    return out;
  }();
  return statuses;
}

std::string to_string(Status status) {
  for (const auto& entry : kNames) {
    if (entry.first == status) return entry.second;
  }
  ILOSA_DEMAND(false && "Status missing from kNames");
  return {};
}

std::ostream& operator<<(std::ostream& out, Status status) { return out << to_string(status); }

Status status_from_string(const std::string& name) {
  std::string known;
  for (const auto& entry : kNames) {
    if (name == entry.second) return entry.first;
    known += known.empty() ? "" : ", ";
    known += entry.second;
  }
  throw InvalidInput("unknown optimisation status '" + name + "'; known: " + known);
}

bool is_converged(Status status) {
  return status == Status::converged_function_tolerance ||
         status == Status::converged_parameter_tolerance ||
         status == Status::converged_gradient_tolerance || status == Status::converged;
}

bool is_usable(Status status) {
  return is_converged(status) || status == Status::max_evaluations || status == Status::max_time ||
         status == Status::roundoff_limited || status == Status::line_search_failed;
}

}  // namespace ilosa::hyperopt
