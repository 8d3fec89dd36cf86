#include "kernels/scaled_distance_form.hpp"

#include "kernels/composite_kernels.hpp"
#include "kernels/constant_kernels.hpp"

namespace ilosa::kernels {
namespace {

const DistanceKernel* plain_distance(const Kernel& k) {
  const auto* d = dynamic_cast<const DistanceKernel*>(&k);
  return d != nullptr && !d->has_shape_parameters() ? d : nullptr;
}

// c · f or f alone, with its parameters starting at `offset`.
bool match_scaled(const Kernel& k, int offset, ScaledDistanceForm& form) {
  if (const auto* d = plain_distance(k)) {
    form.profile = d;
    form.length_scale_index = offset;
    return true;
  }
  const auto* product = dynamic_cast<const ProductKernel*>(&k);
  if (product == nullptr) return false;
  const Kernel& left = product->left();
  const Kernel& right = product->right();
  const auto* c_left = dynamic_cast<const ConstantKernel*>(&left);
  const auto* c_right = dynamic_cast<const ConstantKernel*>(&right);
  if (c_left != nullptr && plain_distance(right) != nullptr) {
    form.scale_index = offset;
    form.scale = c_left->value();
    form.profile = plain_distance(right);
    form.length_scale_index = offset + 1;
    return true;
  }
  if (c_right != nullptr && plain_distance(left) != nullptr) {
    form.profile = plain_distance(left);
    form.length_scale_index = offset;
    form.scale_index = offset + left.num_hyperparameters();
    form.scale = c_right->value();
    return true;
  }
  return false;
}

}  // namespace

std::optional<ScaledDistanceForm> match_scaled_distance(const Kernel& kernel) {
  ScaledDistanceForm form;
  if (match_scaled(kernel, 0, form)) return form;
  const auto* sum = dynamic_cast<const SumKernel*>(&kernel);
  if (sum == nullptr) return std::nullopt;
  const auto* white_right = dynamic_cast<const WhiteKernel*>(&sum->right());
  const auto* white_left = dynamic_cast<const WhiteKernel*>(&sum->left());
  if (white_right != nullptr && match_scaled(sum->left(), 0, form)) {
    form.noise_index = sum->left().num_hyperparameters();
    form.noise = white_right->value();
    return form;
  }
  if (white_left != nullptr && match_scaled(sum->right(), 1, form)) {
    form.noise_index = 0;
    form.noise = white_left->value();
    return form;
  }
  return std::nullopt;
}

}  // namespace ilosa::kernels
