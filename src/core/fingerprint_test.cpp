#include "core/fingerprint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace strata {
namespace fingerprint_test {

std::vector<double> ramp(std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = 0.25 * static_cast<double>(i) - 7;
  return v;
}

TEST(Fingerprint, EqualValuesGiveEqualDigestsAndOneChangeAnother) {
  // 3 * 2^16 doubles: several of the digest's parallel chunks, and a tail.
  std::vector<double> a = ramp(3 * 65536 + 5), b = a;
  EXPECT_EQ(fingerprint(DataArray::external(a.data(), a.size())), fingerprint(DataArray::external(b.data(), b.size())));
  for (std::size_t i : {std::size_t{0}, std::size_t{70000}, b.size() - 1}) {
    std::vector<double> c = a;
    c[i] = std::nextafter(c[i], 1e9);  // the smallest change a solver's step can make
    EXPECT_NE(fingerprint(DataArray::external(a.data(), a.size())), fingerprint(DataArray::external(c.data(), c.size())))
        << "value " << i;
  }
}

TEST(Fingerprint, TheLayoutDoesNotMatterButTheShapeAndTypeDo) {
  // Interleaved x, y, z seen as three strided views, against packed copies of each.
  const std::size_t n = 100000;
  std::vector<double> xyz(3 * n);
  for (std::size_t i = 0; i < xyz.size(); ++i) xyz[i] = 0.001 * static_cast<double>(i * i % 7919);
  for (int c = 0; c < 3; ++c) {
    const DataArray strided(ArrayView<double>::strided(xyz.data() + c, n, 1, 3 * sizeof(double)));
    std::vector<double> packed(n);
    for (std::size_t i = 0; i < n; ++i) packed[i] = xyz[3 * i + c];
    EXPECT_EQ(fingerprint(strided), fingerprint(DataArray::owned(packed))) << "component " << c;
  }
  const std::vector<double> v = ramp(64);
  const std::vector<float> f(v.begin(), v.end());
  EXPECT_NE(fingerprint(DataArray::external(v.data(), 64)), fingerprint(DataArray::external(v.data(), 32, 2)));
  EXPECT_NE(fingerprint(DataArray::external(v.data(), 64)), fingerprint(DataArray::external(v.data(), 63)));
  EXPECT_NE(fingerprint(DataArray::external(v.data(), 32)), fingerprint(DataArray::external(f.data(), 64)));
  EXPECT_EQ(fingerprint(DataArray::external(v.data(), 0)), fingerprint(DataArray::external(v.data() + 1, 0)));
}

}  // namespace fingerprint_test
}  // namespace strata
