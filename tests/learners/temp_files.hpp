#pragma once
// Per-process temporary file names: the release and sanitizer test runs may share /tmp.
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace ilosa::learners::testing {

inline std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "ilosa_learners_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace ilosa::learners::testing
