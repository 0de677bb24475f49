// The checker's rule (docs/golden-format.md) on small synthetic golden and
// candidate files: pass, the tolerance boundary to one ulp, shapes, NaN,
// rows-unordered, schemes, unknown and missing cases and quantities.
#include "synthetic_files.hpp"

#include <veridem_golden/veridem_golden.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace vg = veridem_golden;
using vg::test::CandidateValues;
using vg::test::Quantity;
using vg::test::SyntheticCase;
using vg::test::Values;

namespace test_check {

class Check : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(::testing::TempDir()) / (std::string("veridem_golden_") + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "golden");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Writes the golden file and the candidate, then checks.
  vg::Report run(const std::vector<SyntheticCase>& golden, const CandidateValues& candidate,
                 const std::string& scheme = "velocity-verlet-halfstep") const {
    vg::test::write_golden(golden_path(), golden);
    vg::test::write_candidate(candidate_path(), scheme, candidate);
    return vg::check_files(candidate_path(), (dir_ / "golden").string());
  }
  std::string golden_path() const { return (dir_ / "golden" / "collisions.h5").string(); }
  std::string candidate_path() const { return (dir_ / "candidate.h5").string(); }

  std::filesystem::path dir_;
};

Quantity quantity(const std::string& name, const Values& value, double tolerance_abs, double tolerance_rel) {
  return Quantity{name, value, tolerance_abs, tolerance_rel, "any", "elementwise", {}};
}

Quantity scalar(const std::string& name, double g, double tolerance_abs, double tolerance_rel) {
  return quantity(name, {{g}, {}}, tolerance_abs, tolerance_rel);
}


TEST_F(Check, EqualValuesPass) {
  const vg::Report r = run({{"c", {scalar("e", 0.8, 0, 1e-3), quantity("stress", {{1, 2, 3, 4}, {2, 2}}, 1e-9, 0)}}},
                           {{"c", {{"e", {{0.8}, {}}}, {"stress", {{1, 2, 3, 4}, {2, 2}}}}}});
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_TRUE(r.rows[0].passed);
  EXPECT_TRUE(r.rows[1].passed);
  EXPECT_EQ(r.passed(), 2u);
  EXPECT_EQ(r.failed(), 0u);
  EXPECT_EQ(r.exit_status(), 0);
  EXPECT_EQ(*r.rows[0].index, std::vector<std::size_t>{});
  EXPECT_EQ(r.rows[0].message, "");
}

TEST_F(Check, RelativeToleranceBoundaryToOneUlp) {
  // g = 1, allowed = 2^-20 exactly; 1 ± 2^-20 is exactly at the boundary.
  const double allowed = std::ldexp(1.0, -20);
  const double up = 1 + allowed, down = 1 - allowed;
  const auto row = [&](double c) {
    return run({{"c", {scalar("e", 1.0, 0, allowed)}}}, {{"c", {{"e", {{c}, {}}}}}}).rows.at(0);
  };
  EXPECT_TRUE(row(up).passed);
  EXPECT_TRUE(row(down).passed);
  EXPECT_FALSE(row(std::nextafter(up, 2.0)).passed);
  EXPECT_FALSE(row(std::nextafter(down, 0.0)).passed);
  const vg::Row at = row(up);
  EXPECT_EQ(*at.error, allowed);
  EXPECT_EQ(*at.allowed, allowed);
}

TEST_F(Check, AbsoluteToleranceBoundaryToOneUlp) {
  const auto row = [&](double c) { return run({{"c", {scalar("e", 0.0, 1e-3, 0)}}}, {{"c", {{"e", {{c}, {}}}}}}).rows.at(0); };
  EXPECT_TRUE(row(1e-3).passed);
  EXPECT_TRUE(row(-1e-3).passed);
  EXPECT_FALSE(row(std::nextafter(1e-3, 1.0)).passed);
  EXPECT_FALSE(row(std::nextafter(-1e-3, -1.0)).passed);
}

TEST_F(Check, ZeroToleranceNeedsEquality) {
  const auto row = [&](double c) { return run({{"c", {scalar("e", 0.8, 0, 0)}}}, {{"c", {{"e", {{c}, {}}}}}}).rows.at(0); };
  EXPECT_TRUE(row(0.8).passed);
  EXPECT_FALSE(row(std::nextafter(0.8, 1.0)).passed);
}

TEST_F(Check, ShapeMismatchFailsNamingBothShapes) {
  const vg::Report r = run({{"c", {quantity("stress", {{1, 2, 3, 4, 5, 6, 7, 8, 9}, {3, 3}}, 1, 0)}}},
                           {{"c", {{"stress", {{1, 2, 3, 4, 5, 6}, {2, 3}}}}}});
  const vg::Row& row = r.rows.at(0);
  EXPECT_FALSE(row.passed);
  EXPECT_NE(row.message.find("(2, 3)"), std::string::npos) << row.message;
  EXPECT_NE(row.message.find("(3, 3)"), std::string::npos) << row.message;
  EXPECT_FALSE(row.candidate || row.golden || row.error || row.allowed || row.index);
  EXPECT_EQ(r.exit_status(), 1);
}

TEST_F(Check, ScalarMayBeShapeOne) {
  const vg::Report r = run({{"c", {scalar("e", 0.8, 0, 1e-3)}}}, {{"c", {{"e", {{0.8}, {1}}}}}});
  EXPECT_TRUE(r.rows.at(0).passed);
}

TEST_F(Check, NanAndInfinityNeverPass) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const vg::Report r = run({{"c", {quantity("x", {{1, 2, 3}, {3}}, 1e300, 1e300)}}}, {{"c", {{"x", {{1, bad, 3}, {3}}}}}});
    const vg::Row& row = r.rows.at(0);
    EXPECT_FALSE(row.passed);
    EXPECT_FALSE(row.candidate || row.golden || row.error || row.allowed);
    EXPECT_EQ(*row.index, std::vector<std::size_t>{1});
    EXPECT_NE(row.message.find(std::isnan(bad) ? "nan" : "inf"), std::string::npos) << row.message;
  }
}

TEST_F(Check, RowsUnorderedSortsRowsFirst) {
  Quantity pairs{"contact_pairs", {{0, 1, 0, 2, 1, 2}, {3, 2}}, 0, 0, "any", "rows-unordered", {}};
  Quantity ordered = pairs;
  ordered.name = "ordered_pairs";
  ordered.comparison = "elementwise";
  const Values shuffled{{1, 2, 0, 1, 0, 2}, {3, 2}};
  const vg::Report r = run({{"c", {pairs, ordered}}}, {{"c", {{"contact_pairs", shuffled}, {"ordered_pairs", shuffled}}}});
  EXPECT_TRUE(r.rows.at(0).passed);
  EXPECT_FALSE(r.rows.at(1).passed);
  // A real difference is found, at its index in the sorted rows: (1, 3) sorts last.
  const vg::Report wrong = run({{"c", {pairs}}}, {{"c", {{"contact_pairs", {{1, 3, 0, 1, 0, 2}, {3, 2}}}}}});
  const vg::Row& row = wrong.rows.at(0);
  EXPECT_FALSE(row.passed);
  EXPECT_EQ(*row.index, (std::vector<std::size_t>{2, 1}));
  EXPECT_EQ(*row.candidate, 3);
  EXPECT_EQ(*row.golden, 2);
}

TEST_F(Check, WorstElementIsTheLargestErrorOverAllowed) {
  // Errors 0.5, 0.3, 0 against allowances 1 + 1·|g| = 2, 1, 1: ratios 0.25, 0.3, 0.
  const vg::Report r = run({{"c", {quantity("x", {{1, 0, 0}, {3}}, 1, 1)}}}, {{"c", {{"x", {{1.5, 0.3, 0}, {3}}}}}});
  const vg::Row& row = r.rows.at(0);
  EXPECT_TRUE(row.passed);
  EXPECT_EQ(*row.index, std::vector<std::size_t>{1});
  EXPECT_EQ(*row.error, 0.3);
  EXPECT_EQ(*row.allowed, 1);
  // Any error against a zero allowance is the worst (ratio ∞); error 0 there has ratio 0.
  const vg::Report z = run({{"c", {quantity("x", {{0, 0, 5}, {3}}, 0, 0.5)}}}, {{"c", {{"x", {{0, 1e-300, 6}, {3}}}}}});
  EXPECT_FALSE(z.rows.at(0).passed);
  EXPECT_EQ(*z.rows.at(0).index, std::vector<std::size_t>{1});
  EXPECT_EQ(z.rows.at(0).message, "1 of 3 elements outside the tolerance");
}

TEST_F(Check, EmptyArraysPassWithNullIndex) {
  const vg::Report r = run({{"c", {Quantity{"contact_pairs", {{}, {0, 2}}, 0, 0, "any", "rows-unordered", {}}}}},
                           {{"c", {{"contact_pairs", {{}, {0, 2}}}}}});
  EXPECT_TRUE(r.rows.at(0).passed);
  EXPECT_FALSE(r.rows.at(0).index);
}

TEST_F(Check, OtherSchemesAreSkipped) {
  Quantity position{"position", {{1, 2, 3}, {3}}, 0, 0, "velocity-verlet-halfstep", "elementwise", {}};
  const SyntheticCase c{"c", {scalar("e", 0.8, 0, 1e-3), position}};
  const CandidateValues values{{"c", {{"e", {{0.8}, {}}}, {"position", {{1, 2, 3}, {3}}}}}};
  const vg::Report other = run({c}, values, "leapfrog");
  ASSERT_EQ(other.rows.size(), 1u);
  EXPECT_EQ(other.rows[0].quantity, "e");
  ASSERT_EQ(other.skipped.size(), 1u);
  EXPECT_EQ(*other.skipped[0].quantity, "position");
  EXPECT_EQ(other.skipped[0].reason, "scheme velocity-verlet-halfstep; the candidate's is leapfrog (its value is not judged)");
  EXPECT_EQ(other.exit_status(), 0);
  const vg::Report same = run({c}, values, "velocity-verlet-halfstep");
  EXPECT_EQ(same.rows.size(), 2u);
  EXPECT_TRUE(same.skipped.empty());
}

TEST_F(Check, UnknownCasesAndQuantitiesFail) {
  const vg::Report r = run({{"c", {scalar("e", 0.8, 0, 1e-3)}}},
                           {{"c", {{"e", {{0.8}, {}}}, {"t_cc", {{1}, {}}}}}, {"typo", {{"e", {{0.8}, {}}}}}});
  ASSERT_EQ(r.unknown.size(), 2u);
  EXPECT_EQ(r.unknown[0].case_id, "c");
  EXPECT_EQ(*r.unknown[0].quantity, "t_cc");
  EXPECT_EQ(r.unknown[1].case_id, "typo");
  EXPECT_EQ(r.unknown[1].reason, "no such case in the golden files");
  EXPECT_EQ(r.passed(), 1u);
  EXPECT_EQ(r.failed(), 2u);
  EXPECT_EQ(r.exit_status(), 1);
}

// A collision case leaves e out where its tolerance bound exceeds 0.5
// (docs/golden-format.md): a code that writes e for every collision is not
// failed for it, while a name no case of the kind judges still fails.
TEST_F(Check, AQuantityOtherCasesOfItsKindJudgeIsSkippedNotUnknown) {
  const vg::Report r = run({{"a", {scalar("e", 0.8, 0, 1e-3), scalar("t_c", 1e-4, 1e-9, 0)}}, {"b", {scalar("t_c", 2e-4, 1e-9, 0)}}},
                           {{"a", {{"e", {{0.8}, {}}}, {"t_c", {{1e-4}, {}}}}},
                            {"b", {{"e", {{0.7}, {}}}, {"t_c", {{2e-4}, {}}}, {"stress", {{1}, {}}}}}});
  ASSERT_EQ(r.rows.size(), 3u);
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_EQ(r.skipped[0].case_id, "b");
  EXPECT_EQ(*r.skipped[0].quantity, "e");
  EXPECT_EQ(r.skipped[0].reason, "not judged in this case (other collision cases judge it)");
  ASSERT_EQ(r.unknown.size(), 1u);
  EXPECT_EQ(*r.unknown[0].quantity, "stress");
  EXPECT_EQ(r.unknown[0].reason, "no such quantity in the collision cases");
  EXPECT_EQ(r.exit_status(), 1);
}

TEST_F(Check, PartialCandidateSkipsTheRest) {
  const vg::Report r = run({{"a", {scalar("e", 0.8, 0, 1e-3), scalar("t_c", 1e-4, 1e-9, 0)}}, {"b", {scalar("e", 0.5, 0, 1e-3)}}},
                           {{"a", {{"e", {{0.8}, {}}}}}});
  ASSERT_EQ(r.rows.size(), 1u);
  ASSERT_EQ(r.skipped.size(), 2u);
  EXPECT_EQ(*r.skipped[0].quantity, "t_c");
  EXPECT_EQ(r.skipped[0].reason, "not in the candidate");
  EXPECT_EQ(r.skipped[1].case_id, "b");
  EXPECT_FALSE(r.skipped[1].quantity);  // the whole case
  EXPECT_EQ(r.exit_status(), 0);
}

TEST_F(Check, NothingComparedIsAFailure) {
  const vg::Report r = run({{"a", {scalar("e", 0.8, 0, 1e-3)}}}, {});
  EXPECT_TRUE(r.rows.empty());
  EXPECT_EQ(r.exit_status(), 1);
}

TEST_F(Check, ExactValuesFromTheExpansion) {
  const double t1 = 0.1, t2 = std::ldexp(0.1, -60);
  Quantity t_c = scalar("t_c", t1, 0, 1e-12);
  t_c.expansion = {{t1, t2}, {2}};
  vg::test::write_golden(golden_path(), {{"c", {t_c}}});
  const vg::GoldenFile g = vg::load_golden(golden_path());
  const vg::Expected& e = *g.cases.at(0).find("t_c");
  ASSERT_EQ(e.terms(0).size(), 2u);
  EXPECT_EQ(e.terms(0)[1], t2);
  EXPECT_EQ(e.exact(0), static_cast<long double>(t1) + t2);
  EXPECT_NE(e.exact(0), static_cast<long double>(t1));  // long double holds the second term
}

TEST_F(Check, LoadsInputsAndAttributes) {
  vg::test::write_golden(golden_path(), {{"c", {scalar("e", 0.8, 0, 1e-3)}}});
  const vg::GoldenFile g = vg::load_golden(golden_path());
  EXPECT_EQ(g.family, "collisions");
  EXPECT_EQ(g.schema_version, (std::array<std::int64_t, 2>{1, 0}));
  EXPECT_EQ(g.flags.at("synthetic"), "a test case");
  const vg::Case& c = g.cases.at(0);
  EXPECT_EQ(c.flags, std::vector<std::string>{"synthetic"});
  EXPECT_EQ(c.input.parameters.at(0).name, "contact_end");
  EXPECT_EQ(c.input.parameters.at(0).text, "overlap");
  EXPECT_EQ(*c.input.parameters.at(1).number, 1e5);
  EXPECT_EQ(c.input.parameters.at(1).decimal, "1e5");
  EXPECT_EQ(c.input.particles.count(), 2u);
  EXPECT_EQ(c.input.particles.boundary.size(), 3u);
  EXPECT_EQ(c.input.particles.position.values.at(3), 0.8);
  const vg::Expected& e = c.expected.at(0);
  EXPECT_EQ(e.tolerance_rel, 1e-3);
  EXPECT_EQ(e.scheme, "any");
  EXPECT_FALSE(e.expansion);
}

TEST_F(Check, JsonRowsHoldNullsForAShapeMismatch) {
  const vg::Report r = run({{"c", {quantity("x", {{1, 2}, {2}}, 0, 0)}}}, {{"c", {{"x", {{1, 2, 3}, {3}}}}}});
  const std::string json = vg::format_json(r);
  EXPECT_NE(json.find("\"passed\": false, \"index\": null, \"candidate\": null, \"golden\": null, \"error\": null, \"allowed\": null"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"passed\": 0, \"failed\": 1, \"skipped_count\": 0}"), std::string::npos) << json;
  const std::string table = vg::format_table(r);
  EXPECT_NE(table.find("FAIL"), std::string::npos);
  EXPECT_NE(table.find("0 passed, 1 failed, 0 skipped"), std::string::npos) << table;
}

TEST_F(Check, MalformedGoldenNamesFileAndObject) {
  Quantity bad = scalar("e", 0.8, -1, 0);  // a negative tolerance
  vg::test::write_golden(golden_path(), {{"c", {bad}}});
  try {
    vg::load_golden(golden_path());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(golden_path() + ": /cases/c/expected/e attribute tolerance_abs"), std::string::npos) << e.what();
  }
}

}  // namespace test_check
