// A saved state reads back bit for bit in every precision (io/state_reader.hpp);
// a double file reads exactly into bin50; stages come in run order; a bad
// file, stage or dataset gives a message naming the file and the object.
#include "support/precisions.hpp"
#include "veridem/io/run_writer.hpp"
#include "veridem/io/state_reader.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace veridem {
namespace test_state_reader {

// A file name in the test folder, removed when the test ends.
struct TempFile {
  explicit TempFile(const std::string& name) : path(::testing::TempDir() + "state_reader_" + name) {}
  ~TempFile() { std::remove(path.c_str()); }
  std::string path;
};

const std::string scene_text = "# a scene\nseed = 3  # with UTF-8: ε, σ\n";

template <class T> void write_run_file(const std::string& path, const std::vector<std::pair<std::string, System<T>>>& stages) {
  Scene scene;
  scene.source_text = scene_text;
  std::vector<StageRecord<T>> records;
  for (const auto& [name, state] : stages) {
    StageRecord<T> r;
    r.name = name;
    r.final_state = state;
    r.outcome = "written by the test";
    records.push_back(r);
  }
  write_run(path, scene, records, T(1) / 3, T(1));
}

// Values easy to lose: full-precision fractions, -0, subnormals, the ends of
// the range.  Wider types are stored as float64 terms, so their range here is
// double's, with every digit above double's smallest subnormal.
template <class T> std::vector<T> awkward_values() {
  using std::ldexp;
  constexpr bool wide = expansion_terms<T>() > 1;
  using range = std::numeric_limits<std::conditional_t<wide, double, T>>;
  const int lowest_full_exponent = wide ? std::numeric_limits<T>::digits - 1073 : range::min_exponent;
  const T third = T(1) / 3;
  return {third,
          -T(2) / 3,
          from_decimal<T>("0.1"),
          pi<T>(),
          -T(0),
          T(0),
          T(range::denorm_min()),
          T(range::min() - range::denorm_min()),  // the largest subnormal
          T(range::min()),
          T(range::max()),
          -ldexp(third, range::max_exponent - 2),
          ldexp(third, lowest_full_exponent)};
}

// Each value in several roles (not a physical state: only storage is tested).
template <class T> System<T> awkward_system() {
  const std::vector<T> v = awkward_values<T>();
  const std::size_t n = v.size();
  System<T> s;
  for (std::size_t i = 0; i < n; ++i) {
    s.particles.position.emplace_back(v[i], v[(i + 1) % n], v[(i + 2) % n]);
    s.particles.velocity.emplace_back(-T(0), v[(i + 3) % n], v[(i + 5) % n]);
    s.particles.radius.push_back(v[(i + 7) % n]);
    s.particles.mass.push_back(v[(i + 11) % n]);
  }
  s.box.reference_edges = Vec3<T>(v[0], v[2], v[3]);
  s.box.strain = Vec3<T>(-T(0), v[7], v[11]);
  s.time = v[2];
  return s;
}

// No particles, in a unit box (PeriodicBox leaves reference_edges unset).
template <class T> System<T> empty_system(const T& time) {
  System<T> s;
  s.box.reference_edges = Vec3<T>::Ones();
  s.time = time;
  return s;
}

// Calls check(read value, written value, what) for every stored value.
template <class R, class W, class Check> void compare_states(const System<R>& read, const System<W>& written, Check check) {
  ASSERT_EQ(read.particles.size(), written.particles.size());
  ASSERT_EQ(read.particles.position.size(), written.particles.position.size());
  ASSERT_EQ(read.particles.velocity.size(), written.particles.velocity.size());
  for (std::size_t i = 0; i < written.particles.size(); ++i) {
    const std::string p = "particle " + std::to_string(i) + " ";
    for (int k = 0; k < 3; ++k) {
      check(read.particles.position[i][k], written.particles.position[i][k], p + "position");
      check(read.particles.velocity[i][k], written.particles.velocity[i][k], p + "velocity");
    }
    check(read.particles.radius[i], written.particles.radius[i], p + "radius");
    check(read.particles.mass[i], written.particles.mass[i], p + "mass");
  }
  for (int k = 0; k < 3; ++k) {
    check(read.box.reference_edges[k], written.box.reference_edges[k], "box reference edge");
    check(read.box.strain[k], written.box.strain[k], "box strain");
  }
  check(read.time, written.time, "time");
}

// Same value and same sign (== does not tell -0 from +0); for the Boost
// types also the same exact decimal text.
template <class T> void expect_identical(const T& read, const T& written, const std::string& what) {
  using std::signbit;
  EXPECT_TRUE(read == written && bool(signbit(read)) == bool(signbit(written)))
      << what << ": read " << to_decimal(read) << ", wrote " << to_decimal(written);
  if constexpr (!std::is_floating_point_v<T>) {
    EXPECT_EQ(to_decimal(read), to_decimal(written)) << what;
  }
}

template <class T> class StateReader : public ::testing::Test {};
TYPED_TEST_SUITE(StateReader, testing::AllPrecisions, testing::PrecisionName);

TYPED_TEST(StateReader, ReadsTheSavedStateBitForBit) {
  using T = TypeParam;
  const TempFile file(std::string(precision_name<T>()) + ".h5");
  const System<T> written = awkward_system<T>();
  write_run_file<T>(file.path, {{"1_randomise", empty_system<T>(0)}, {"2_compress", written}});

  compare_states(read_state<T>(file.path, "2_compress"), written,
                 [](const T& r, const T& w, const std::string& what) { expect_identical(r, w, what); });
  EXPECT_TRUE(read_state<T>(file.path, "1_randomise").particles.position.empty());
  EXPECT_EQ(read_precision(file.path), PrecisionOf<T>::value);
  EXPECT_EQ(read_scene_text(file.path), scene_text);
  const h5::InputFile run = open_run_file(file.path);
  EXPECT_EQ(run.read_string_attribute("/", "dt"), to_decimal(T(1) / 3));
  EXPECT_EQ(run.read_float64_attribute("/", "k_star"), 1.0);
}

// Every value of a Narrow file is a Wide value: it reads back exactly.  The
// sign is compared on its own: Boost 1.74 turns float128 -0 into bin50 +0.
template <class Narrow, class Wide> void expect_exact_when_widened() {
  const TempFile file(std::string(precision_name<Narrow>()) + "_as_" + std::string(precision_name<Wide>()) + ".h5");
  const System<Narrow> written = awkward_system<Narrow>();
  write_run_file<Narrow>(file.path, {{"1_run", written}});
  compare_states(read_state<Wide>(file.path), written, [](const Wide& r, const Narrow& w, const std::string& what) {
    using std::signbit;
    EXPECT_TRUE(r == Wide(w) && bool(signbit(r)) == bool(signbit(w)))
        << what << ": read " << to_decimal(r) << ", wrote " << to_decimal(w);
  });
}

TEST(StateReaderAcrossPrecisions, FloatFileAsDouble) { expect_exact_when_widened<float, double>(); }
TEST(StateReaderAcrossPrecisions, DoubleFileAsBin50) { expect_exact_when_widened<double, bin50>(); }  // no expansion
TEST(StateReaderAcrossPrecisions, LongDoubleFileAsFloat128) { expect_exact_when_widened<long double, float128>(); }
TEST(StateReaderAcrossPrecisions, Float128FileAsBin50) { expect_exact_when_widened<float128, bin50>(); }

TEST(StateReaderAcrossPrecisions, Bin50FileAsDoubleRoundsToNearest) {
  const TempFile file("bin50_as_double.h5");
  const System<bin50> written = awkward_system<bin50>();
  write_run_file<bin50>(file.path, {{"1_run", written}});
  compare_states(read_state<double>(file.path), written, [](double r, const bin50& w, const std::string& what) {
    expect_identical(r, static_cast<double>(w), what);
  });
}

TEST(StateReaderStages, AreInRunOrderAndTheLastIsTheDefault) {
  const TempFile file("twelve_stages.h5");
  std::vector<std::pair<std::string, System<double>>> stages;
  std::vector<std::string> names;
  for (int i = 1; i <= 12; ++i) {
    names.push_back(std::to_string(i) + "_run");
    stages.emplace_back(names.back(), empty_system<double>(i));
  }
  write_run_file<double>(file.path, stages);
  EXPECT_EQ(stage_names(file.path), names);
  EXPECT_EQ(read_state<double>(file.path).time, 12);  // not 9_run, the last by name
  EXPECT_EQ(read_state<double>(file.path, "10_run").time, 10);
}

// veridem's first writer (commit c176337) stored fixed-length strings, sized
// without room for a NUL.
void write_fixed_length_string(hid_t parent, const char* name, const std::string& value, bool as_attribute) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size());
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hid_t space = H5Screate(H5S_SCALAR);
  if (as_attribute) {
    const hid_t a = H5Acreate2(parent, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, value.c_str());
    H5Aclose(a);
  } else {
    const hid_t d = H5Dcreate2(parent, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, value.c_str());
    H5Dclose(d);
  }
  H5Sclose(space);
  H5Tclose(type);
}

TEST(StateReaderFirstWriter, ReadsFixedLengthStrings) {
  const TempFile file("fixed_length_strings.h5");
  {
    h5::OutputFile out(file.path);
    const h5::Node root = out.root();
    write_fixed_length_string(root.id(), "format", "veridem-run", true);
    write_fixed_length_string(root.id(), "precision", "float128", true);
    write_fixed_length_string(root.id(), "scene", scene_text, false);
    write_state(root.group("stages").group("1_run").group("state"), empty_system<float128>(3));
    out.commit();
  }
  EXPECT_EQ(read_precision(file.path), Precision::quad);
  EXPECT_EQ(read_scene_text(file.path), scene_text);
  EXPECT_EQ(read_state<float128>(file.path).time, 3);
}

// The message of the runtime_error f throws.
template <class F> std::string error_of(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception";
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(StateReaderErrors, AMissingFile) {
  const std::string path = ::testing::TempDir() + "state_reader_no_such_file.h5";
  const std::string message = error_of([&] { read_state<double>(path); });
  EXPECT_TRUE(contains(message, path + ": no such file")) << message;
}

TEST(StateReaderErrors, AFileThatIsNotHDF5) {
  const TempFile file("text.h5");
  std::ofstream(file.path) << "seed = 3\n";
  ::testing::internal::CaptureStderr();
  const std::string message = error_of([&] { read_state<double>(file.path); });
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_TRUE(contains(message, file.path + ": not an HDF5 file")) << message;
}

TEST(StateReaderErrors, AnHDF5FileThatIsNotARunFile) {
  const TempFile file("not_a_run.h5");
  {
    h5::OutputFile out(file.path);
    out.root().attribute("format", "something-else");
    out.commit();
  }
  const std::string message = error_of([&] { stage_names(file.path); });
  EXPECT_TRUE(contains(message, file.path + ": not a veridem run file")) << message;
}

TEST(StateReaderErrors, AnUnknownStageListsThePresentOnes) {
  const TempFile file("unknown_stage.h5");
  write_run_file<double>(file.path, {{"1_randomise", empty_system(0.0)}, {"2_compress", empty_system(1.0)}});
  const std::string message = error_of([&] { read_state<double>(file.path, "7_shear"); });
  EXPECT_TRUE(contains(message, file.path + ": no stage 7_shear (the file has 1_randomise, 2_compress)")) << message;
}

// A run file whose one stage "1_partial" holds only radius and mass.
void write_partial_state(const std::string& path, const std::vector<double>& radius, const std::vector<double>& mass) {
  h5::OutputFile out(path);
  out.root().attribute("format", "veridem-run");
  const h5::Node state = out.root().group("stages").group("1_partial").group("state");
  write_exact(state, "radius", radius, {radius.size()});
  write_exact(state, "mass", mass, {mass.size()});
  out.commit();
}

TEST(StateReaderErrors, AMissingDatasetIsNamedAndHDF5PrintsNothing) {
  const TempFile file("missing_dataset.h5");
  write_partial_state(file.path, {1, 2}, {3, 4});
  ::testing::internal::CaptureStderr();
  const std::string message = error_of([&] { read_state<float128>(file.path); });
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_TRUE(contains(message, file.path + ": no dataset /stages/1_partial/state/position")) << message;
}

TEST(StateReaderErrors, AWrongShapeIsNamed) {
  const TempFile file("wrong_shape.h5");
  write_partial_state(file.path, {1, 2}, {3});
  const std::string message = error_of([&] { read_state<double>(file.path); });
  EXPECT_TRUE(contains(message, file.path + ": /stages/1_partial/state/mass has shape (1), expected (2)")) << message;
}

}  // namespace test_state_reader
}  // namespace veridem
