#pragma once
// Per-process temporary directories: the release and sanitizer test runs may share /tmp.
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace ilosa::experiments::testing {

/// A fresh, empty directory for one test.
inline std::string temp_dir(const std::string& name) {
  const auto path = std::filesystem::path(::testing::TempDir()) /
                    ("ilosa_experiments_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return path.string();
}

}  // namespace ilosa::experiments::testing
