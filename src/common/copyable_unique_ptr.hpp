#pragma once
// An owning pointer to a polymorphic object that copies by cloning it (as Drake's
// copyable_unique_ptr), so that a class holding one gets a correct `= default` copy constructor
// instead of a hand-written one that must list every member. T must have
// `std::unique_ptr<T> clone() const`. Moves leave the source empty, like std::unique_ptr.
#include <memory>
#include <utility>

namespace ilosa {

template <typename T>
class copyable_unique_ptr {
 public:
  copyable_unique_ptr() = default;
  copyable_unique_ptr(std::nullptr_t) {}  // NOLINT: converts like std::unique_ptr
  copyable_unique_ptr(std::unique_ptr<T> owned) : ptr_(std::move(owned)) {}  // NOLINT
  copyable_unique_ptr(const copyable_unique_ptr& other)
      : ptr_(other.ptr_ ? other.ptr_->clone() : nullptr) {}
  copyable_unique_ptr(copyable_unique_ptr&&) noexcept = default;
  copyable_unique_ptr& operator=(const copyable_unique_ptr& other) {
    if (this != &other) ptr_ = other.ptr_ ? other.ptr_->clone() : nullptr;
    return *this;
  }
  copyable_unique_ptr& operator=(copyable_unique_ptr&&) noexcept = default;
  copyable_unique_ptr& operator=(std::unique_ptr<T> owned) {
    ptr_ = std::move(owned);
    return *this;
  }

  T* get() const { return ptr_.get(); }
  T& operator*() const { return *ptr_; }
  T* operator->() const { return ptr_.get(); }
  explicit operator bool() const { return static_cast<bool>(ptr_); }
  void reset() { ptr_.reset(); }

 private:
  std::unique_ptr<T> ptr_;
};

template <typename T>
bool operator==(const copyable_unique_ptr<T>& p, std::nullptr_t) {
  return !p;
}
template <typename T>
bool operator!=(const copyable_unique_ptr<T>& p, std::nullptr_t) {
  return static_cast<bool>(p);
}

}  // namespace ilosa
