// `ilosa lasa` end to end on one shape (heavily subsampled, few restarts) and on a folder, and
// bad input failing with exit code 2 and a message naming the field.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/csv_table.hpp"

namespace {

const std::string kData = std::string(ILOSA_SOURCE_DIR) + "/data/lasa/";

std::string temp_dir(const std::string& name) {
  const std::string dir =
      ::testing::TempDir() + "ilosa_lasa_cli_" + std::to_string(::getpid()) + "_" + name;
  std::filesystem::create_directories(dir);
  return dir;
}

int run(const std::string& arguments, const std::string& log) {
  const std::string command = std::string(ILOSA_EXE) + " " + arguments + " > " + log + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const char* kQuickConfig = "every: 60\nrestarts: 1\nthreads: 1\nconvergence_grid: 3\n";

TEST(LasaCli, OneShapeWritesReproductionsAndMetrics) {
  const std::string dir = temp_dir("one");
  ilosa::write_file_atomically(dir + "/quick.yaml", kQuickConfig);
  ASSERT_EQ(run("lasa --data " + kData + "Angle.csv --out " + dir + "/out --config " + dir +
                    "/quick.yaml",
                dir + "/log"),
            0)
      << ilosa::read_file(dir + "/log");
  const auto reproductions = ilosa::CsvTable::read(dir + "/out/reproductions.csv");
  EXPECT_EQ(reproductions.header(), (std::vector<std::string>{"demo", "t", "x", "y"}));
  const auto shape = ilosa::CsvTable::read(kData + "Angle.csv");
  // Demonstration 0 starts where the data's does, in the file's unit (mm).
  EXPECT_NEAR(reproductions.values()(0, 2), shape.values()(0, 2), 1e-9);
  EXPECT_NEAR(reproductions.values()(0, 3), shape.values()(0, 3), 1e-9);
  EXPECT_EQ(reproductions.values().col(0).maxCoeff(), 6);

  const auto metrics = nlohmann::json::parse(ilosa::read_file(dir + "/out/metrics.json"));
  for (const char* key :
       {"dtw_mm", "sea_mm2", "vrms_mm_per_s", "end_error_mm", "fit_seconds", "rollout_seconds"}) {
    ASSERT_TRUE(metrics.contains(key)) << key;
    EXPECT_TRUE(metrics[key].is_number()) << key;
    ASSERT_EQ(metrics["demos"].size(), 7u);
    EXPECT_TRUE(metrics["demos"][0].contains(key) || std::string(key) == "fit_seconds") << key;
  }
  // Even 1-in-60 subsampling follows the shape to within a few millimetres on average.
  EXPECT_LT(metrics["dtw_mm"].get<double>(), 10.0);
  EXPECT_EQ(metrics["training_samples"], 7 * 15);
  EXPECT_EQ(metrics["convergence"]["with_prior"]["reached"].size(), 9u);
  EXPECT_GE(metrics["convergence"]["with_prior"]["fraction"].get<double>(), 0.0);
  for (const char* figure : {"/out/field.png", "/out/convergence.png"})
    EXPECT_EQ(ilosa::read_file(dir + figure).substr(1, 3), "PNG") << figure;
}

TEST(LasaCli, AllWritesOneRowPerShapeAndAMeanRow) {
  const std::string dir = temp_dir("all");
  std::filesystem::create_directories(dir + "/shapes");
  for (const char* shape : {"Line", "Sine"})
    std::filesystem::copy_file(kData + shape + ".csv", dir + "/shapes/" + shape + ".csv",
                               std::filesystem::copy_options::overwrite_existing);
  ilosa::write_file_atomically(
      dir + "/quick.yaml",
      std::string(kQuickConfig) + "stabilizer: variance-gradient\nfigures: false\n");
  ASSERT_EQ(
      run("lasa --all " + dir + "/shapes --out " + dir + "/out --config " + dir + "/quick.yaml",
          dir + "/log"),
      0)
      << ilosa::read_file(dir + "/log");
  const std::string csv = ilosa::read_file(dir + "/out/summary.csv");
  EXPECT_EQ(csv.rfind("shape,dtw_mm,", 0), 0u) << csv;
  EXPECT_NE(csv.find("\nLine,"), std::string::npos);
  EXPECT_NE(csv.find("\nSine,"), std::string::npos);
  EXPECT_NE(csv.find("\nmean,"), std::string::npos);
  EXPECT_NE(ilosa::read_file(dir + "/out/summary.md").find("| mean |"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/Sine/metrics.json"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/Sine/field.png"));
}

TEST(LasaCli, BadInputIsExitCodeTwoNamingTheField) {
  const std::string dir = temp_dir("bad");
  ilosa::write_file_atomically(dir + "/novy.csv", "demo,t,x,y,vx\n0,0,1,1,1\n0,1,0,0,0\n");
  EXPECT_EQ(run("lasa --data " + dir + "/novy.csv --out " + dir + "/out", dir + "/log"), 2);
  EXPECT_NE(ilosa::read_file(dir + "/log").find("vy"), std::string::npos)
      << ilosa::read_file(dir + "/log");
  ilosa::write_file_atomically(dir + "/bad.yaml", "restarts: -3\n");
  EXPECT_EQ(
      run("lasa --data " + kData + "Line.csv --out " + dir + "/out --config " + dir + "/bad.yaml",
          dir + "/log"),
      2);
  EXPECT_NE(ilosa::read_file(dir + "/log").find("restarts"), std::string::npos);
  EXPECT_EQ(run("lasa --out " + dir + "/out", dir + "/log"), 2);
  EXPECT_EQ(run("lasa --all " + dir + "/missing --out " + dir + "/out", dir + "/log"), 2);
}

}  // namespace
