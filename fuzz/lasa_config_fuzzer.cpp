// LASA configs (`ilosa lasa --config`): any file gives a valid configuration or InvalidInput.
#include <cstddef>
#include <cstdint>

#include "common/errors.hpp"
#include "fuzz_input_file.hpp"
#include "lasa/lasa_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = ilosa::fuzz::write_input_file(data, size, ".yaml");
  try {
    ilosa::lasa::read_lasa_config(path);
  } catch (const ilosa::InvalidInput&) {
  }
  return 0;
}
