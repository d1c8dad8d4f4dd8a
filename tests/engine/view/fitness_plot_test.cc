#include "engine/view/fitness_plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "base/input_error.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

// Columns in another order than `animat evolve` writes them, and one it does not write.
constexpr const char* kCsv =
    "generation,mean_fitness,extra,best_fitness,median_fitness\n"
    "0,0.5,x,1.5,0.25\n"
    "1,0.75,y,2.5,0.5\n"
    "2,-0.5,z,3.75,0.125\n"
    "3,0,w,3.5,0\n";

class FitnessPlot : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("animat_fitness_plot_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  // The message fitness_chart throws, "" when it throws nothing.
  std::string error() {
    try {
      fitness_chart(dir_);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  // The message for a generations.csv of the required columns and these rows.
  std::string error_of_rows(const std::string& rows) {
    write("generations.csv", "generation,best_fitness,mean_fitness,median_fitness\n" + rows);
    return error();
  }
  std::string csv() const { return (dir_ / "generations.csv").string(); }
  fs::path dir_;
};

TEST_F(FitnessPlot, SeriesByColumnNameWithTheBestSoFar) {
  write("generations.csv", kCsv);
  write("experiment.yaml", "format: animat-experiment\nversion: 1\nname: tiny_run\n");
  const Chart c = fitness_chart(dir_);
  ASSERT_EQ(c.series.size(), 4u);
  EXPECT_EQ(c.series[0].name, "best so far");
  EXPECT_EQ(c.series[1].name, "best");
  EXPECT_EQ(c.series[2].name, "mean");  // no std_fitness column: no band
  EXPECT_EQ(c.series[3].name, "median");
  for (const ChartSeries& s : c.series) ASSERT_EQ(s.points.size(), 4u);
  EXPECT_TRUE(c.series[2].band_lo.empty());
  EXPECT_FALSE(c.series[1].line);  // each generation's best as points
  EXPECT_EQ(c.series[1].points[2].x, 2);
  EXPECT_EQ(c.series[1].points[2].y, 3.75);
  EXPECT_EQ(c.series[1].points[3].y, 3.5);
  EXPECT_EQ(c.series[0].points[3].y, 3.75);  // the best so far does not fall
  EXPECT_EQ(c.series[2].points[2].y, -0.5);
  EXPECT_EQ(c.series[3].points[1].y, 0.5);
  EXPECT_EQ(c.title, "fitness over generations, " + dir_.string() + " (tiny_run)");
  const AxisTicks y = chart_ticks(c, true), x = chart_ticks(c, false);
  EXPECT_LE(y.lo, -0.5);
  EXPECT_GE(y.hi, 3.75);
  EXPECT_LE(x.lo, 0);
  EXPECT_GE(x.hi, 3);

  const std::string svg = fitness_plot_svg({dir_}, "my title");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  for (const char* s :
       {">best so far<", ">best<", ">mean<", ">median<", ">my title<", ">generation<"})
    EXPECT_NE(svg.find(s), std::string::npos) << s;
}

TEST_F(FitnessPlot, TheSpreadIsABandAroundTheMean) {
  write("generations.csv",
        "generation,best_fitness,mean_fitness,median_fitness,std_fitness,min_fitness,best_so_far\n"
        "0,2,1,1,0.5,0,2\n1,3,2,2,,0,3\n");
  const Chart c = fitness_chart(dir_);
  EXPECT_EQ(c.series[2].name, "mean ± sd");
  ASSERT_EQ(c.series[2].band_lo.size(), 2u);
  EXPECT_EQ(c.series[2].band_lo[0], 0.5);
  EXPECT_EQ(c.series[2].band_hi[0], 1.5);
  EXPECT_TRUE(std::isnan(c.series[2].band_lo[1]));  // an empty field leaves a gap
  EXPECT_NE(chart_svg(c).find("<polygon"), std::string::npos);
}

TEST_F(FitnessPlot, SeveralRunsGiveTheirMedianAndRange) {
  const fs::path a = dir_ / "seed1", b = dir_ / "seed2", d = dir_ / "seed3";
  for (const fs::path& p : {a, b, d}) fs::create_directories(p);
  std::ofstream(a / "generations.csv") << "generation,best_fitness,mean_fitness,median_fitness\n"
                                          "0,1,0,0\n1,4,0,0\n2,2,0,0\n";
  std::ofstream(b / "generations.csv") << "generation,best_fitness,mean_fitness,median_fitness\n"
                                          "0,2,0,0\n1,2,0,0\n";
  std::ofstream(d / "generations.csv") << "generation,best_fitness,mean_fitness,median_fitness\n"
                                          "0,3,0,0\n1,5,0,0\n";
  const Chart c = fitness_chart(std::vector<fs::path>{a, b, d});
  ASSERT_EQ(c.series.size(), 4u);
  EXPECT_EQ(c.series[0].name, "seed1");
  EXPECT_EQ(c.series[0].points.size(), 3u);
  EXPECT_EQ(c.series[0].points[2].y, 4);  // best so far
  const ChartSeries& m = c.series[3];
  ASSERT_EQ(m.points.size(), 2u);  // the generations every run reached
  EXPECT_EQ(m.points[0].y, 2);
  EXPECT_EQ(m.points[1].y, 4);
  EXPECT_EQ(m.band_lo[1], 2);
  EXPECT_EQ(m.band_hi[1], 5);
  EXPECT_EQ(c.title, "best fitness so far, 3 runs");
}

TEST_F(FitnessPlot, ABrokenExperimentFileOnlyDropsTheNameFromTheTitle) {
  write("generations.csv", kCsv);
  write("experiment.yaml", "format: animat-experiment\nversion: 1\nga: [\n");
  EXPECT_EQ(fitness_chart(dir_).title, "fitness over generations, " + dir_.string());
  fs::remove(dir_ / "experiment.yaml");
  EXPECT_EQ(fitness_chart(dir_).title, "fitness over generations, " + dir_.string());
}

TEST_F(FitnessPlot, CrlfLinesAndSpacesAreRead) {
  write("generations.csv",
        "generation, best_fitness ,mean_fitness,median_fitness\r\n0, 1 ,2,3\r\n1,4,5,6\r\n");
  const Chart c = fitness_chart(dir_);
  ASSERT_EQ(c.series[1].points.size(), 2u);
  EXPECT_EQ(c.series[1].points[0].y, 1);
  EXPECT_EQ(c.series[3].points[1].y, 6);
}

TEST_F(FitnessPlot, MissingRunDirectoryOrFile) {
  const fs::path gone = dir_ / "nope";
  try {
    fitness_chart(gone);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), gone.string() + ": no such run directory");
  }
  EXPECT_EQ(error().rfind(csv() + ": missing", 0), 0u) << error();
}

TEST_F(FitnessPlot, EmptyOrHeaderOnlyHasNoGenerationsYet) {
  write("generations.csv", "");
  EXPECT_EQ(error(), csv() + ": no generations yet");
  write("generations.csv", "generation,best_fitness,mean_fitness,median_fitness,viable_fraction\n");
  EXPECT_EQ(error(), csv() + ": no generations yet");
}

TEST_F(FitnessPlot, MissingColumnNamesIt) {
  write("generations.csv", "generation,best_fitness,mean_fitness\n0,1,2\n");
  EXPECT_EQ(error(), csv() + ":1:1: median_fitness: no such column in the header");
}

TEST_F(FitnessPlot, NonNumericCellGivesLineAndColumn) {
  EXPECT_EQ(error_of_rows("0,1,2,3\n1,abc,2,3\n"),
            csv() + ":3:3: best_fitness: not a number ('abc')");
  EXPECT_EQ(error_of_rows("0,1,2,3\n1,2,3,4x\n"),
            csv() + ":3:7: median_fitness: not a number ('4x')");
  EXPECT_EQ(error_of_rows("0,1,,3\n"), csv() + ":2:5: mean_fitness: not a number ('')");
}

TEST_F(FitnessPlot, WrongNumberOfFieldsGivesTheLine) {
  EXPECT_EQ(error_of_rows("0,1,2,3\n1,2,3,4\n2,3,4\n"),
            csv() + ":4:1: 3 fields where the header has 4");
  EXPECT_EQ(error_of_rows("0,1,2,3,4\n"), csv() + ":2:1: 5 fields where the header has 4");
}

}  // namespace
}  // namespace animat
