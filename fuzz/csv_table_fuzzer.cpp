// The CSV reader of demonstrations, event streams and LASA shapes: any file gives a table or
// InvalidInput, and a table it gives has one value per header column in every row.
#include <cstddef>
#include <cstdint>

#include "common/csv_table.hpp"
#include "common/errors.hpp"
#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = ilosa::fuzz::write_input_file(data, size, ".csv");
  try {
    const auto table = ilosa::CsvTable::read(path);
    if (static_cast<std::size_t>(table.values().cols()) != table.header().size()) __builtin_trap();
    if (!table.values().allFinite()) __builtin_trap();
  } catch (const ilosa::InvalidInput&) {
  }
  return 0;
}
