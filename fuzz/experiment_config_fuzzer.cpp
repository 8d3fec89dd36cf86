// Experiment configs (YAML): any document gives a validated definition or InvalidInput.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/errors.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/yaml_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto document = ilosa::experiments::parse_yaml(text, "fuzz.yaml");
    ilosa::experiments::parse_experiment(document, "fuzz.yaml");
    ilosa::experiments::parse_experiment(document, "fuzz.yaml", /*quick=*/true);
  } catch (const ilosa::InvalidInput&) {
  }
  return 0;
}
