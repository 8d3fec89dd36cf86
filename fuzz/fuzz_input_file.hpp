#pragma once
// For readers that take a path: the fuzzer's bytes as a file. One file per process, rewritten
// for every input, in the temporary folder (tmpfs on most machines).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace ilosa::fuzz {

inline std::string write_input_file(const std::uint8_t* data, std::size_t size,
                                    const char* suffix) {
  static const std::string path = [&] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir != nullptr ? dir : "/tmp") + "/ilosa-fuzz-" +
           std::to_string(::getpid()) + suffix;
  }();
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, file) != size) std::abort();
  std::fclose(file);
  return path;
}

}  // namespace ilosa::fuzz
