// Playback of a recorded run (`ilosa view`): RunPlayback reads the run folder (the fixture in
// tests/teach/data/run-unplug), gives frames with the row's numbers and the arm's link poses and
// the saved model's field, and names the file (and the field) of a folder that is not a run;
// ViewServer answers the page's routes and refuses a bad row with a 400 naming it.
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/csv_table.hpp"
#include "common/errors.hpp"
#include "teach/run_playback.hpp"
#include "teach/static_files.hpp"
#include "teach/view_server.hpp"

// After Eigen: the header defines names that clash with Eigen's internals when it comes first.
#include <httplib.h>

namespace ilosa::teach {
namespace {

namespace fs = std::filesystem;
const std::string kRun = "tests/teach/data/run-unplug";

// A copy of the fixture in a fresh temporary folder, to break one file of.
struct BrokenRun {
  BrokenRun() {
    std::random_device seed;
    dir = fs::temp_directory_path() / ("ilosa-view-test-" + std::to_string(seed()));
    fs::create_directories(dir);
    for (const char* name : {"metrics.json", "timeseries.csv", "model.json"})
      fs::copy_file(fs::path(kRun) / name, dir / name);
  }
  ~BrokenRun() { fs::remove_all(dir); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
  }
  fs::path dir;
};

std::string error_of(const std::string& dir) {
  try {
    RunPlayback run(dir);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(RunPlayback, FramesCarryTheRowsNumbersAndTheArmsLinks) {
  const RunPlayback run(kRun);
  const CsvTable table = CsvTable::read(kRun + "/timeseries.csv");
  ASSERT_EQ(run.rows(), table.rows());
  EXPECT_EQ(run.summary()["task"], "unplug");
  EXPECT_NEAR(run.summary()["period_s"].get<double>(), 0.04, 1e-9);
  EXPECT_GE(run.summary()["episodes"].size(), 2u);
  EXPECT_GT(run.summary()["n_data"].get<long>(), 0);
  const Eigen::Index row = 123;
  const nlohmann::json frame = run.frame(row);
  EXPECT_EQ(frame["row"], row);
  EXPECT_DOUBLE_EQ(frame["t"].get<double>(), table.values()(row, table.column_index("t")));
  EXPECT_DOUBLE_EQ(frame["tcp"][1].get<double>(), table.values()(row, table.column_index("y")));
  EXPECT_DOUBLE_EQ(frame["stiffness"][2].get<double>(),
                   table.values()(row, table.column_index("kz")));
  ASSERT_EQ(frame["links"].size(), 8u);
  // The last link pose is the TCP, from the joints through the nominal kinematics: it lands
  // where the run measured the TCP (within the model's difference from the simulation's).
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(frame["links"][7][i].get<double>(), frame["tcp"][i].get<double>(), 0.01);
  EXPECT_EQ(run.scene()["task"], "unplug");
  EXPECT_GT(run.scene()["props"].size(), 0u) << "the socket and the plug";
  const nlohmann::json field = run.field(row);
  EXPECT_GT(field["samples"].get<int>(), 0);
  EXPECT_THROW(run.frame(run.rows()), InvalidInput);
}

TEST(RunPlayback, AFolderThatIsNotARunIsRefusedNamingTheFile) {
  EXPECT_NE(error_of("no/such/folder").find("--run"), std::string::npos);
  EXPECT_NE(error_of("tests").find("metrics.json"), std::string::npos);
  {
    BrokenRun broken;
    fs::remove(broken.dir / "timeseries.csv");
    EXPECT_NE(error_of(broken.dir.string()).find("timeseries.csv"), std::string::npos);
  }
  {
    BrokenRun broken;
    broken.write("timeseries.csv", "phase,episode,t\n1,0,0\n");
    const std::string e = error_of(broken.dir.string());
    EXPECT_NE(e.find("timeseries.csv"), std::string::npos) << e;
    EXPECT_NE(e.find("q1"), std::string::npos) << e;
  }
  {
    BrokenRun broken;
    broken.write("model.json", "{\"format\": 1");
    EXPECT_NE(error_of(broken.dir.string()).find("model.json"), std::string::npos);
  }
  {
    BrokenRun broken;
    broken.write("metrics.json", "{\"config\": {\"task\": {\"name\": \"juggle\"}}}");
    const std::string e = error_of(broken.dir.string());
    EXPECT_NE(e.find("metrics.json"), std::string::npos) << e;
    EXPECT_NE(e.find("juggle"), std::string::npos) << e;
  }
}

TEST(ViewServer, AnswersThePagesRoutesAndRefusesABadRow) {
  ViewServer server(std::make_unique<RunPlayback>(kRun), default_web_root(), 0);
  server.start();
  httplib::Client client("127.0.0.1", server.port());
  auto scene = client.Get("/api/scene");
  ASSERT_TRUE(scene);
  EXPECT_EQ(scene->status, 200);
  EXPECT_EQ(nlohmann::json::parse(scene->body)["view"]["rows"], 408);
  auto frame = client.Get("/api/frame?row=5");
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->status, 200);
  EXPECT_EQ(nlohmann::json::parse(frame->body)["row"], 5);
  for (const char* bad :
       {"/api/frame?row=-1", "/api/frame?row=x", "/api/frame", "/api/field?row=9999"}) {
    auto res = client.Get(bad);
    ASSERT_TRUE(res) << bad;
    EXPECT_EQ(res->status, 400) << bad;
    EXPECT_NE(nlohmann::json::parse(res->body)["error"].get<std::string>().find("row"),
              std::string::npos)
        << bad;
  }
  auto field = client.Get("/api/field?row=0");
  ASSERT_TRUE(field);
  EXPECT_EQ(field->status, 200);
  server.stop();
}

}  // namespace
}  // namespace ilosa::teach
