// copyable_unique_ptr: copies clone the pointee (a new object of the dynamic type, equal value,
// independent afterwards), moves transfer it, and an empty pointer copies as empty.
#include "common/copyable_unique_ptr.hpp"

#include <memory>
#include <string>

#include <gtest/gtest.h>

namespace ilosa {
namespace {

struct Shape {
  virtual ~Shape() = default;
  virtual std::unique_ptr<Shape> clone() const = 0;
  virtual std::string name() const = 0;
  int size = 1;
};

struct Circle final : Shape {
  std::unique_ptr<Shape> clone() const override { return std::make_unique<Circle>(*this); }
  std::string name() const override { return "circle"; }
};

struct Holder {
  copyable_unique_ptr<Shape> shape;
  int id = 0;
};

TEST(CopyableUniquePtr, ACopyClonesThePointeeAndStaysIndependent) {
  Holder original{std::unique_ptr<Shape>(std::make_unique<Circle>()), 7};
  original.shape->size = 3;
  Holder copy = original;  // the defaulted copy of the holder
  ASSERT_TRUE(copy.shape);
  EXPECT_NE(copy.shape.get(), original.shape.get());
  EXPECT_EQ(copy.shape->name(), "circle");
  EXPECT_EQ(copy.shape->size, 3);
  EXPECT_EQ(copy.id, 7);
  original.shape->size = 5;
  EXPECT_EQ(copy.shape->size, 3);
  original.shape.reset();
  EXPECT_EQ(copy.shape->size, 3);
}

TEST(CopyableUniquePtr, AssignmentClonesAndMovesTransfer) {
  copyable_unique_ptr<Shape> a(std::make_unique<Circle>());
  copyable_unique_ptr<Shape> b;
  EXPECT_TRUE(b == nullptr);
  b = a;
  EXPECT_NE(b.get(), a.get());
  b->size = 9;
  EXPECT_EQ(a->size, 1);
  Shape* const held = b.get();
  copyable_unique_ptr<Shape> c = std::move(b);
  EXPECT_EQ(c.get(), held);
  EXPECT_TRUE(b == nullptr);  // NOLINT: a moved-from pointer is empty, like std::unique_ptr
  const copyable_unique_ptr<Shape> empty;
  const copyable_unique_ptr<Shape> empty_copy = empty;
  EXPECT_FALSE(empty_copy);
  c = empty_copy;
  EXPECT_TRUE(c == nullptr);
}

}  // namespace
}  // namespace ilosa
