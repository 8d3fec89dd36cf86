// The HTTP API of `ilosa teach` against a real server on a free loopback port: the contract's
// routes and keys, errors that name what is wrong, the token, a second client refused control,
// a flood refused, and a recording that replays to the saved model bit for bit.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "learners/model_file.hpp"
#include "session/recording.hpp"
#include "teach/static_files.hpp"
#include "teach/teach_server.hpp"
// Last: OpenSSL's headers, which it includes, define macros that clash with Eigen's templates.
#include <httplib.h>

namespace ilosa::teach {
namespace {

std::string temp_dir(const std::string& name) {
  return ::testing::TempDir() + "ilosa_teach_" + std::to_string(::getpid()) + "_" + name;
}

class Server {
 public:
  explicit Server(ServerOptions options = {}, const std::string& record = "") {
    options.port = 0;
    options.web_root = ILOSA_SOURCE_DIR "/web";
    options.record_dir = record;
    session::SessionSetup setup;
    server = std::make_unique<TeachServer>(session::make_simulated_session(setup), setup, options);
    server->start();
    client = std::make_unique<httplib::Client>("127.0.0.1", server->port());
  }
  nlohmann::json post(const std::string& route, const std::string& body, int expected = 200,
                      const std::string& id = "test") {
    httplib::Headers headers{{"X-Ilosa-Client", id}};
    auto r = client->Post(route.c_str(), headers, body, "application/json");
    EXPECT_TRUE(r) << route;
    if (!r) return nullptr;
    EXPECT_EQ(r->status, expected) << route << " " << body << " -> " << r->body;
    return nlohmann::json::parse(r->body);
  }
  nlohmann::json get(const std::string& route, int expected = 200) {
    auto r = client->Get(route.c_str());
    EXPECT_TRUE(r) << route;
    if (!r) return nullptr;
    EXPECT_EQ(r->status, expected) << route << " -> " << r->body;
    return nlohmann::json::parse(r->body, nullptr, false);
  }
  std::unique_ptr<TeachServer> server;
  std::unique_ptr<httplib::Client> client;
};

void wait_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

TEST(TeachServer, StateHasTheContractKeys) {
  Server s;
  wait_s(0.1);
  const auto state = s.get("/api/state");
  for (const char* key : {"phase", "t", "tcp", "attractor", "stiffness", "variance", "n_data",
                          "real_time_factor", "missed_deadlines"})
    EXPECT_TRUE(state.contains(key)) << key;
  EXPECT_EQ(state["phase"], "idle");
  EXPECT_EQ(state["tcp"].size(), 3u);
  EXPECT_GT(state["t"].get<double>(), 0.0);
  const auto scene = s.get("/api/scene");
  EXPECT_EQ(scene["task"], "unplug");
  EXPECT_FALSE(scene["props"].empty());
  EXPECT_EQ(s.get("/api/frame")["links"].size(), 8u);
  EXPECT_TRUE(s.get("/api/field").is_null());
}

TEST(TeachServer, BadRequestsGet400NamingWhatIsWrong) {
  Server s;
  auto error = [&](const std::string& route, const std::string& body) {
    return s.post(route, body, 400)["error"].get<std::string>();
  };
  EXPECT_NE(error("/api/command", "{\"command\": \"fly\"}").find("'fly'"), std::string::npos);
  EXPECT_NE(error("/api/command", "{\"command\": 3}").find("command"), std::string::npos);
  EXPECT_NE(error("/api/command", "{\"command\": \"save\"}").find("path"), std::string::npos);
  EXPECT_NE(error("/api/command", "{\"command\": \"train\"}").find("demonstration"),
            std::string::npos);
  EXPECT_NE(error("/api/command", "[1,2]").find("object"), std::string::npos);
  EXPECT_NE(error("/api/input", "{\"teleop\": [0, 2, 0]}").find("teleop"), std::string::npos);
  EXPECT_NE(error("/api/input", "{\"teleop\": [0, 0]}").find("3 numbers"), std::string::npos);
  EXPECT_NE(error("/api/input", "{\"hand_force\": [0, \"x\", 0]}").find("hand_force[1]"),
            std::string::npos);
  EXPECT_NE(error("/api/input", "{\"speed\": 1}").find("'speed'"), std::string::npos);
  EXPECT_NE(error("/api/input", "{not json").find("JSON"), std::string::npos);
  EXPECT_NE(error("/api/input", std::string(10000, ' ')).find("bytes"), std::string::npos);
  EXPECT_NE(error("/api/input", std::string(2 << 20, 'x')).find("body"), std::string::npos);
  EXPECT_EQ(s.get("/api/nothing", 404)["error"], "no such page or route");
  EXPECT_EQ(s.get("/static/../CMakeLists.txt", 404).is_object(), true);
  // Still running and answering.
  EXPECT_EQ(s.get("/api/state")["phase"], "idle");
}

TEST(TeachServer, ASecondClientWatchesAndAFloodIsRefused) {
  Server s;
  s.post("/api/input", "{\"teleop\": [0, 0, 0]}", 200, "first");
  const auto refused = s.post("/api/input", "{\"teleop\": [0, 0, 0]}", 409, "second");
  EXPECT_NE(refused["error"].get<std::string>().find("read-only"), std::string::npos);
  EXPECT_EQ(s.get("/api/state")["controller"], "first");
  int too_many = 0;
  for (int i = 0; i < 400; ++i) {
    auto r = s.client->Post("/api/input", httplib::Headers{{"X-Ilosa-Client", "first"}},
                            "{\"teleop\": [0, 0, 0]}", "application/json");
    ASSERT_TRUE(r);
    if (r->status == 429) ++too_many;
  }
  EXPECT_GT(too_many, 0);
  EXPECT_EQ(s.get("/api/state")["phase"], "idle");
}

TEST(TeachServer, TokenIsRequiredOnEveryRequest) {
  ServerOptions options;
  options.token = "s3cret";
  Server s(options);
  EXPECT_EQ(s.get("/api/state", 401)["error"].get<std::string>().find("token") != std::string::npos,
            true);
  EXPECT_EQ(s.get("/api/state?token=s3cret")["phase"], "idle");
  auto r = s.client->Get("/api/scene", httplib::Headers{{"Authorization", "Bearer s3cret"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_NE(s.server->url().find("?token=s3cret"), std::string::npos);
  // Not on loopback without a token: refused before it listens.
  ServerOptions open;
  open.host = "0.0.0.0";
  open.web_root = ILOSA_SOURCE_DIR "/web";
  session::SessionSetup setup;
  EXPECT_THROW(TeachServer(session::make_simulated_session(setup), setup, open), InvalidInput);
}

TEST(TeachServer, ScriptedSessionRecordsAndReplaysToTheSavedModel) {
  const std::string dir = temp_dir("record");
  const std::string saved = temp_dir("saved.json");
  {
    Server s({}, dir);
    s.post("/api/command", "{\"command\": \"demonstrate\"}");
    s.post("/api/input", "{\"hand_force\": [0, 0, 40]}");
    wait_s(0.5);
    s.post("/api/input", "{\"hand_force\": [0, 5, 0]}");
    wait_s(1.0);
    s.post("/api/input", "{\"hand_force\": [0, 0, 0]}");
    s.post("/api/command", "{\"command\": \"stop\"}");
    EXPECT_EQ(s.post("/api/command", "{\"command\": \"train\"}")["phase"], "trained");
    EXPECT_EQ(s.post("/api/command", "{\"command\": \"run\"}")["phase"], "run");
    wait_s(0.3);
    s.post("/api/input", "{\"teleop\": [0, 0.8, 0]}");
    wait_s(0.2);
    s.post("/api/input", "{\"teleop\": [0, 0, 0]}");
    s.post("/api/command", "{\"command\": \"goal\"}");
    wait_s(0.2);
    const auto field = s.get("/api/field");
    EXPECT_EQ(field["force"].size(), 121u);
    EXPECT_EQ(field["variance"].size(), 576u);
    const auto state = s.get("/api/state");
    EXPECT_EQ(state["phase"], "run");
    EXPECT_GT(state["n_data"].get<int>(), 10);
    s.post("/api/command", "{\"command\": \"save\", \"path\": \"" + saved + "\"}");
    s.server->stop();
  }
  ASSERT_TRUE(std::filesystem::exists(saved));
  auto replayed = session::replay_recording(dir);
  ASSERT_NE(replayed->learner(), nullptr);
  EXPECT_GT(replayed->learner()->counters().feedback_steps, 5);
  const std::string again = temp_dir("replayed.json");
  learners::save_model(*replayed->learner(), again);
  EXPECT_EQ(read_file(again), read_file(dir + "/model.json"));
  std::filesystem::remove_all(dir);
  std::filesystem::remove(saved);
  std::filesystem::remove(again);
}

}  // namespace
}  // namespace ilosa::teach
