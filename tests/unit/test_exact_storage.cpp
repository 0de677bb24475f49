// Every precision round-trips losslessly through the float64 expansion the
// HDF5 files use (io/exact_values.hpp), also after a real write and read.
#include "support/precisions.hpp"
#include "veridem/io/exact_values.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdio>
#include <fstream>

namespace veridem {
namespace test_exact_storage {

template <class T> class ExactStorage : public ::testing::Test {};
TYPED_TEST_SUITE(ExactStorage, testing::AllPrecisions, testing::PrecisionName);

// A value with all digits of T set: sqrt(2) scaled over many decades.
template <class T> T full_precision_value(int exponent) {
  using std::sqrt;
  using std::ldexp;
  return ldexp(sqrt(T(2)), exponent) / 3;
}

TYPED_TEST(ExactStorage, ExpansionSumsBackExactly) {
  using T = TypeParam;
  for (int exponent = -60; exponent <= 60; exponent += 7) {
    const T x = full_precision_value<T>(exponent);
    const std::vector<double> terms = expansion(x);
    ASSERT_EQ(terms.size(), static_cast<std::size_t>(expansion_terms<T>()));
    T sum = 0;
    for (auto it = terms.rbegin(); it != terms.rend(); ++it) sum += T(*it);
    EXPECT_EQ(sum, x) << to_decimal(x);
  }
}

// Read a float64 dataset back with the plain HDF5 C API.
std::vector<double> read_dataset(const std::string& file, const std::string& name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  std::vector<double> out(H5Sget_simple_extent_npoints(space));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

TYPED_TEST(ExactStorage, HDF5FileHoldsTheExactValues) {
  using T = TypeParam;
  const std::string path = ::testing::TempDir() + "exact_" + std::string(precision_name<T>()) + ".h5";
  std::vector<T> values;
  for (int e = -30; e <= 30; e += 3) values.push_back(full_precision_value<T>(e));
  {
    h5::OutputFile file(path);
    write_exact(file.root(), "x", values, {values.size()});
    file.commit();
  }
  const std::vector<double> nearest = read_dataset(path, "x");
  ASSERT_EQ(nearest.size(), values.size());
  if constexpr (expansion_terms<T>() == 1) {
    for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(T(nearest[i]), values[i]);
  } else {
    const std::vector<double> terms = read_dataset(path, "x_expansion");
    const std::size_t k = expansion_terms<T>();
    for (std::size_t i = 0; i < values.size(); ++i) {
      T sum = 0;
      for (std::size_t t = k; t-- > 0;) sum += T(terms[i * k + t]);
      EXPECT_EQ(sum, values[i]);
      EXPECT_EQ(nearest[i], terms[i * k]);
    }
  }
  std::remove(path.c_str());
}

TEST(OutputFile, AnUncommittedFileLeavesNothingAndDamagesNothing) {
  const std::string path = ::testing::TempDir() + "keep.h5";
  { std::ofstream(path) << "precious"; }
  {
    h5::OutputFile file(path);
    file.root().attribute("half", "written");
    // destroyed without commit(), as when a run throws
  }
  std::ifstream in(path);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "precious");
  std::remove(path.c_str());
}

}  // namespace test_exact_storage
}  // namespace veridem
