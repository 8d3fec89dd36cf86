#pragma once
// Helpers of the session tests: a temporary path per process, and a model's document as text.
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "learners/model_file.hpp"
#include "session/teaching_session.hpp"

namespace ilosa::session::testing {

inline std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "ilosa_session_" + std::to_string(::getpid()) + "_" + name;
}

/// The learner's full model document (databases, θ, counters) as text; "" without a learner.
inline std::string model_text(const TeachingSession& session) {
  return session.learner() ? learners::model_to_json(*session.learner()).dump() : std::string();
}

inline void advance(TeachingSession& session, int ticks) {
  for (int i = 0; i < ticks; ++i) session.advance();
}

}  // namespace ilosa::session::testing
