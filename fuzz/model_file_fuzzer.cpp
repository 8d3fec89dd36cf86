// Model files (`replay`, `field`, `train` output read back): any file gives a learner that can
// command, or InvalidInput.
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "common/errors.hpp"
#include "fuzz_input_file.hpp"
#include "learners/model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = ilosa::fuzz::write_input_file(data, size, ".json");
  try {
    auto learner = ilosa::learners::load_model(path);
    if (learner->size() > 0) {
      const Eigen::Vector3d x = learner->state().positions_m.row(0).transpose();
      auto command = learner->make_command();
      learner->command(x, Eigen::Vector4d(1, 0, 0, 0), command);
    }
  } catch (const ilosa::InvalidInput&) {
  }
  return 0;
}
