// Event streams (`ilosa replay --events`): any file, replayed through a small trained model,
// gives the replay's table or InvalidInput.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "common/atomic_file.hpp"
#include "common/csv_table.hpp"
#include "common/errors.hpp"
#include "fuzz_input_file.hpp"
#include "learners/model_file.hpp"
#include "learners/replay.hpp"

namespace {

/// The model the corpus's event streams are replayed through: fuzz/models/small_model.json.
const std::string& model_json() {
  static const std::string text = ilosa::read_file(ILOSA_FUZZ_MODEL);
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = ilosa::fuzz::write_input_file(data, size, ".csv");
  try {
    const ilosa::CsvTable events = ilosa::CsvTable::read(path);
    auto learner = ilosa::learners::model_from_json(nlohmann::json::parse(model_json()));
    ilosa::learners::replay_events(*learner, events);
  } catch (const ilosa::InvalidInput&) {
  }
  return 0;
}
