// `glow solve`: the CSV it promises, its options and its errors, run as a user would run it.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "io/atomic_file.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace glow {
namespace {

// The subcommand must exist: a missing one is a failure, not a skip.
#define GLOW_REQUIRE_SOLVE_COMMAND() \
  ASSERT_EQ(test::runCommand(test::cli() + " solve --help").exit_code, 0) << "glow has no solve subcommand"

struct Csv {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
};

Csv readCsv(const std::string& path) {
  std::istringstream in(readTextFile(path));
  Csv csv;
  std::string line, cell;
  std::getline(in, line);
  std::istringstream h(line);
  while (std::getline(h, cell, ',')) csv.header.push_back(cell);
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::map<std::string, std::string> row;
    for (const std::string& name : csv.header) {
      std::getline(r, cell, ',');
      row[name] = cell;
    }
    csv.rows.push_back(row);
  }
  return csv;
}

std::string writePreset(const test::TempDir& dir, const std::string& discharge) {
  const std::string path = dir.file("p.json");
  std::ofstream(path) << R"({"format": "glow-preset", "version": 1, "discharge": )" << discharge
                      << R"(, "strands": [
      {"points": [[0, 0, 0], [0, 0, 0.1], [0, 0, 0.2], [0, 0, 0.3]]},
      {"points": [[1, 0, 0], [1, 0.05, 0.1], [1.05, 0, 0.2], [1, 0, 0.3]],
       "discharge": {"gas": "argon", "eta": 3.0}}]})";
  return path;
}

TEST(SolveCommand, WritesEveryNodeOfEveryStrand) {
  GLOW_REQUIRE_SOLVE_COMMAND();
  test::TempDir dir;
  const std::string preset = writePreset(dir, R"({"gas": "neon"})");
  const auto r = test::runCommand(test::cli() + " solve " + preset + " --integrator rk4 --steps 10 --out " +
                                  dir.file("profile.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Csv csv = readCsv(dir.file("profile.csv"));
  for (const char* column : {"strand", "s", "gamma", "w", "alpha", "power", "cumulative_power", "max_step_rate",
                             "substeps", "clamped", "saturated", "unstable"})
    EXPECT_NE(std::find(csv.header.begin(), csv.header.end(), column), csv.header.end()) << column;
  ASSERT_EQ(csv.rows.size(), 2u * 11u);
  for (const auto& row : csv.rows) {
    EXPECT_EQ(row.at("integrator"), "rk4");
    EXPECT_EQ(row.at("steps"), "10");
    EXPECT_GE(std::stod(row.at("gamma")), 0.0);
    EXPECT_GT(std::stod(row.at("w")), 0.0);
  }
  EXPECT_EQ(std::stod(csv.rows.front().at("s")), 0.0);
  EXPECT_NEAR(std::stod(csv.rows[10].at("s")), 0.3, 1e-9);  // the straight strand's length
  EXPECT_NE(r.output.find("solved 2 strands"), std::string::npos) << r.output;
}

TEST(SolveCommand, PointWiseAgreesWithCachedAndRawEulerIsFlagged) {
  GLOW_REQUIRE_SOLVE_COMMAND();
  test::TempDir dir;
  const std::string preset = writePreset(dir, R"({"ionization": "direct", "alpha0": 0, "eta": 300, "field": "uniform"})");
  auto solve = [&](const std::string& options, const std::string& out) {
    const auto r = test::runCommand(test::cli() + " solve " + preset + " " + options + " --out " + dir.file(out));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return readCsv(dir.file(out));
  };
  const Csv cached = solve("--steps 30 --mode cached", "c.csv");
  const Csv pointwise = solve("--steps 30 --mode pointwise", "p.csv");
  ASSERT_EQ(cached.rows.size(), pointwise.rows.size());
  for (size_t i = 0; i < cached.rows.size(); ++i) {
    const double a = std::stod(cached.rows[i].at("gamma")), b = std::stod(pointwise.rows[i].at("gamma"));
    EXPECT_NEAR(a, b, 1e-12 * std::max(a, 1e-300));
  }
  // h|k| = 300 * 0.3 / 10 = 9 on the straight strand: raw forward Euler goes negative.
  const Csv raw = solve("--integrator euler --steps 10 --policy raw", "r.csv");
  EXPECT_EQ(raw.rows.front().at("unstable"), "1");
  EXPECT_EQ(raw.rows.front().at("clamped"), "1");
  const Csv fixed = solve("--integrator euler --steps 10", "d.csv");
  EXPECT_EQ(fixed.rows.front().at("unstable"), "0");
}

TEST(SolveCommand, ErrorsAreReported) {
  GLOW_REQUIRE_SOLVE_COMMAND();
  test::TempDir dir;
  const std::string preset = writePreset(dir, R"({"gas": "neon"})");
  EXPECT_NE(test::runCommand(test::cli() + " solve " + preset + " --integrator leapfrog --out x.csv").exit_code, 0);
  EXPECT_NE(test::runCommand(test::cli() + " solve " + preset + " --steps 0 --out x.csv").exit_code, 0);
  const auto missing = test::runCommand(test::cli() + " solve " + dir.file("none.json") + " --out " + dir.file("x.csv"));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("glow: error"), std::string::npos) << missing.output;
  const std::string bad = writePreset(dir, R"({"cutoff": 7})");
  const auto range = test::runCommand(test::cli() + " solve " + bad + " --out " + dir.file("x.csv"));
  EXPECT_EQ(range.exit_code, 1);
  EXPECT_NE(range.output.find("cutoff"), std::string::npos) << range.output;
  const auto help = test::runCommand(test::cli() + " solve --help");
  EXPECT_NE(help.output.find("--integrator"), std::string::npos);
  EXPECT_NE(help.output.find("pointwise"), std::string::npos);
  // Ranges print as preset errors do, in the shortest form that reads back as the same number.
  EXPECT_NE(help.output.find("[1e-12, 0.1]"), std::string::npos) << help.output;
  const auto tolerance = test::runCommand(test::cli() + " solve " + preset + " --tolerance 0.1000001 --out x.csv");
  EXPECT_EQ(tolerance.exit_code, 2);
  EXPECT_NE(tolerance.output.find("value 0.1000001 is outside the allowed range [1e-12, 0.1]"), std::string::npos)
      << tolerance.output;
}

TEST(SolveCommand, NumbersAreReadAsNumbers) {
  // "1e3" is a thousand steps; "2.5" steps is not a count. The CSV's estimate and flag columns.
  GLOW_REQUIRE_SOLVE_COMMAND();
  test::TempDir dir;
  const std::string preset = writePreset(dir, R"({"gas": "neon"})");
  const auto r = test::runCommand(test::cli() + " solve " + preset + " --steps 1e3 --out " + dir.file("p.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Csv csv = readCsv(dir.file("p.csv"));
  EXPECT_EQ(csv.rows.front().at("steps"), "1000");
  EXPECT_EQ(csv.rows.size(), 2u * 1001u);
  for (const char* column : {"estimated_error", "inaccurate", "negligible_from"})
    EXPECT_NE(std::find(csv.header.begin(), csv.header.end(), column), csv.header.end()) << column;
  EXPECT_LE(std::stod(csv.rows.front().at("estimated_error")), 0.01);
  const auto fraction = test::runCommand(test::cli() + " solve " + preset + " --steps 2.5 --out " + dir.file("q.csv"));
  EXPECT_EQ(fraction.exit_code, 2);
  EXPECT_NE(fraction.output.find("expected a whole number in [1, 1000000], got \"2.5\""), std::string::npos)
      << fraction.output;
}

TEST(SolveCommand, AnAccuracyTargetSaysWhatItChoseAndMeetsIt) {
  // The same strands solved to --accuracy 1e-4 and, as the reference, with rk45 at 1e-10: every
  // strand's Q(L) within the target, and the CSV and the summary say what the solver chose.
  GLOW_REQUIRE_SOLVE_COMMAND();
  test::TempDir dir;
  const std::string preset = writePreset(dir, R"({"gas": "neon", "beta": 0})");
  const auto r = test::runCommand(test::cli() + " solve " + preset + " --accuracy 1e-4 --out " + dir.file("a.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("chosen for the accuracy target: 2 exponential"), std::string::npos) << r.output;
  const auto ref = test::runCommand(test::cli() + " solve " + preset + " --integrator rk45 --tolerance 1e-10 --out " +
                                    dir.file("r.csv"));
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  const Csv got = readCsv(dir.file("a.csv")), want = readCsv(dir.file("r.csv"));
  auto lastPower = [](const Csv& csv, const std::string& strand) {
    double q = -1.0;
    for (const auto& row : csv.rows)
      if (row.at("strand") == strand) q = std::stod(row.at("cumulative_power"));
    return q;
  };
  for (const char* strand : {"0", "1"}) {
    const double q = lastPower(got, strand), qRef = lastPower(want, strand);
    ASSERT_GT(qRef, 0.0);
    EXPECT_LE(std::abs(q - qRef), 1e-4 * qRef) << "strand " << strand;
  }
  const auto& row = got.rows.front();
  EXPECT_EQ(row.at("accuracy"), "0.0001");
  EXPECT_EQ(row.at("integrator"), "exponential");
  EXPECT_NE(row.at("choice").find("exponential"), std::string::npos);
  // beta = 0: no recombination; a tip field with Townsend's kappa, and diffusion.
  EXPECT_EQ(row.at("terms").find("recombination"), std::string::npos) << row.at("terms");
  for (const char* term : {"ionisation varies", "field varies", "diffusion"})
    EXPECT_NE(row.at("terms").find(term), std::string::npos) << row.at("terms");
  EXPECT_GT(std::stoll(row.at("evaluations")), 0);
  EXPECT_EQ(want.rows.front().at("choice"), "as set");
  const auto range = test::runCommand(test::cli() + " solve " + preset + " --accuracy 0.5 --out " + dir.file("x.csv"));
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_NE(range.output.find("[0, 0.1]"), std::string::npos) << range.output;
}

}  // namespace
}  // namespace glow
