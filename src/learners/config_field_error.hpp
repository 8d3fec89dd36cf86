#pragma once
// A learner config's field that breaks its rule. what() reads "learner config: <field> <rule>",
// as every learner config message; field() and rule() apart let a reader that holds the learner
// config under a path of its own say "<path>.<field>: <rule>" (an experiment's `learner`).
#include <string>
#include <utility>

#include "common/errors.hpp"

namespace ilosa::learners {

class InvalidField : public InvalidInput {
 public:
  InvalidField(std::string field, std::string rule)
      : InvalidInput("learner config: " + field + " " + rule),
        field_(std::move(field)),
        rule_(std::move(rule)) {}
  const std::string& field() const { return field_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string field_, rule_;
};

/// Throws InvalidField(field, the streamed rule parts) unless `condition` holds.
template <typename... Parts>
void require_field(bool condition, const std::string& field, const Parts&... rule) {
  if (!condition) throw InvalidField(field, detail::concat(rule...));
}

}  // namespace ilosa::learners
