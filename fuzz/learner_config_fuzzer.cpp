// Learner configs (`ilosa train --config`): any file gives a valid configuration or InvalidInput.
#include <cstddef>
#include <cstdint>

#include "common/errors.hpp"
#include "fuzz_input_file.hpp"
#include "learners/config_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = ilosa::fuzz::write_input_file(data, size, ".yaml");
  try {
    const auto config = ilosa::learners::read_config_file(path);
    config.validate();
  } catch (const ilosa::InvalidInput&) {
  }
  return 0;
}
