#include "core/data_array.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace strata {
namespace array_view_test {

struct Node {  // a solver's array-of-structs layout
  std::int32_t flag;
  double x, y, z;
  float temperature;
};

TEST(ArrayView, ContiguousTuples) {
  const std::vector<float> xyz = {0, 1, 2, 3, 4, 5};
  ArrayView<float> view(xyz.data(), 2, 3);
  EXPECT_EQ(view.size(), 2u);
  EXPECT_EQ(view.components(), 3);
  EXPECT_TRUE(view.contiguous());
  EXPECT_EQ(view(1, 2), 5.f);
}

TEST(ArrayView, ArrayOfStructsAndStructOfArraysReadTheSame) {
  std::vector<Node> nodes(5);
  std::vector<double> xs(5), ys(5), zs(5);
  for (int i = 0; i < 5; ++i) {
    nodes[i] = {i, 1.0 * i, 2.0 * i + 1, -3.0 * i, 0.5f * i};
    xs[i] = nodes[i].x;
    ys[i] = nodes[i].y;
    zs[i] = nodes[i].z;
  }
  const auto aos = ArrayView<double>::strided(&nodes[0].x, nodes.size(), 3, sizeof(Node));
  const auto soa = ArrayView<double>::soa({xs.data(), ys.data(), zs.data()}, xs.size());
  EXPECT_FALSE(aos.contiguous());
  EXPECT_FALSE(soa.contiguous());
  for (std::size_t i = 0; i < 5; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(aos(i, c), soa(i, c));
  const auto temperature = ArrayView<float>::strided(&nodes[0].temperature, nodes.size(), 1, sizeof(Node));
  EXPECT_EQ(temperature(4), 2.0f);
}

TEST(ArrayView, UnalignedMemoryIsRead) {
  std::vector<std::byte> bytes(1 + 3 * sizeof(std::int64_t));
  const std::int64_t values[3] = {7, -8, 1LL << 40};
  std::memcpy(bytes.data() + 1, values, sizeof(values));
  ArrayView<std::int64_t> view(reinterpret_cast<const std::int64_t*>(bytes.data() + 1), 3);
  EXPECT_FALSE(view.contiguous());  // misaligned: no raw-pointer fast path
  EXPECT_EQ(view(2), 1LL << 40);
}

TEST(ArrayView, RejectsTooManyComponents) {
  float x = 0;
  EXPECT_THROW(ArrayView<float>(&x, 1, 10), Error);
}

TEST(DataArray, OwnedArrayIsAViewOverItsVector) {
  DataArray a = DataArray::owned(std::vector<std::int16_t>{1, -2, 3, 4}, 2);
  EXPECT_EQ(a.dtype(), DType::Int16);
  EXPECT_EQ(a.size(), 2u);
  EXPECT_TRUE(a.owns_memory());
  DataArray copy = a;  // copies the view, shares the memory
  EXPECT_EQ(copy.view<std::int16_t>().data(), a.view<std::int16_t>().data());
  EXPECT_EQ(copy.as_double(0, 1), -2.0);
  EXPECT_THROW(a.view<float>(), Error);
}

TEST(DataArray, ExternalArrayDoesNotOwn) {
  const double values[] = {1.5, 2.5};
  DataArray a = DataArray::external(values, 2);
  EXPECT_FALSE(a.owns_memory());
  EXPECT_EQ(a.view<double>().data(), values);
  const double sum = a.visit([](auto view) {
    double s = 0;
    for (std::size_t i = 0; i < view.size(); ++i) s += static_cast<double>(view(i));
    return s;
  });
  EXPECT_EQ(sum, 4.0);
}

TEST(DType, NamesRoundTrip) {
  for (int i = 0; i < kDTypeCount; ++i) {
    const auto t = static_cast<DType>(i);
    EXPECT_EQ(dtype_from_name(dtype_name(t)), t);
  }
  EXPECT_EQ(dtype_size(DType::Float64), 8u);
  EXPECT_FALSE(dtype_from_name("Float16").has_value());
}

}  // namespace array_view_test
}  // namespace strata
