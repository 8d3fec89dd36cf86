// The command line end to end: `ilosa train --preset reference` then `ilosa replay` on
// data/reference-replay/ must match reference_out.csv (the README's tolerances), the model must
// keep its configuration, and bad input must fail with exit code 2, never a crash.
#include <cstdlib>
#include <fstream>
#include <string>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include "temp_files.hpp"

#include "common/atomic_file.hpp"
#include "common/csv_table.hpp"

namespace {

const std::string kData = std::string(ILOSA_SOURCE_DIR) + "/data/reference-replay/";

int run(const std::string& arguments) {
  const std::string command = std::string(ILOSA_EXE) + " " + arguments + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Cli, TrainReferenceThenReplayMatchesThePublicCode) {
  const std::string dir = ilosa::learners::testing::temp_path("");
  const std::string model = dir + "cli_reference_model.json";
  const std::string out = dir + "cli_reference_out.csv";
  const std::string saved = dir + "cli_reference_model2.json";
  ASSERT_EQ(run("train --demo " + kData + "demo.csv --out " + model + " --preset reference"), 0);
  ASSERT_EQ(run("replay --model " + model + " --events " + kData + "events.csv --out " + out +
                " --save " + saved),
            0);
  const auto a = ilosa::CsvTable::read(out);
  const auto b = ilosa::CsvTable::read(kData + "reference_out.csv");
  ASSERT_EQ(a.header(), b.header());
  ASSERT_EQ(a.rows(), b.rows());
  const Eigen::MatrixXd d = (a.values() - b.values()).cwiseAbs();
  EXPECT_LE(d.middleCols(1, 3).maxCoeff(), 1e-4);
  EXPECT_LE(d.middleCols(4, 3).maxCoeff(), 1.0);
  EXPECT_LE(d.col(7).maxCoeff(), 1e-6);
  EXPECT_LE(d.middleCols(8, 3).maxCoeff(), 0.05);
  EXPECT_EQ(d.rightCols(2).maxCoeff(), 0);
  // The model keeps the preset's configuration; the saved one carries the corrections.
  const auto doc = nlohmann::json::parse(ilosa::read_file(model));
  EXPECT_EQ(doc["config"]["force_split"], "one-sided");
  const auto corrected = nlohmann::json::parse(ilosa::read_file(saved));
  EXPECT_EQ(corrected["database"]["positions"].size(), b.values()(b.rows() - 1, 11));
  EXPECT_GT(corrected["counters"]["feedback_steps"].get<long>(), 0);
}

TEST(Cli, BadInputIsExitCodeTwo) {
  const std::string dir = ilosa::learners::testing::temp_path("");
  EXPECT_EQ(run("train --demo " + kData + "events.csv --out " + dir + "x.json"), 2);
  EXPECT_EQ(run("train --demo " + kData + "demo.csv --out " + dir + "x.json --preset fancy"), 2);
  ilosa::write_file_atomically(dir + "broken.json", "{\"format\": \"ilosa-learner-model\", ");
  EXPECT_EQ(run("replay --model " + dir + "broken.json --events " + kData + "events.csv --out " +
                dir + "o.csv"),
            2);
  ilosa::write_file_atomically(dir + "cfg.yaml", "add_point_threshold: 1.5\n");
  EXPECT_EQ(run("train --demo " + kData + "demo.csv --out " + dir + "x.json --config " + dir +
                "cfg.yaml"),
            2);
}

}  // namespace
