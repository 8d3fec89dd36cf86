#include "teach/teach_server.hpp"

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "learners/model_file.hpp"
#include "teach/api_requests.hpp"
#include "teach/control_arbiter.hpp"
#include "teach/field_slice.hpp"
#include "teach/http_json.hpp"
#include "teach/realtime_loop.hpp"
#include "teach/scene_json.hpp"
#include "teach/static_files.hpp"

namespace ilosa::teach {
namespace {

using Clock = std::chrono::steady_clock;
/// The stream sends at most this often (s): above the page's 30 Hz, below the 100 Hz ticks.
constexpr double kStreamPeriodS = 1.0 / 60.0;
/// Many keep-alive connections (each tab: a stream and its requests) hold a worker each.
constexpr std::size_t kWorkerThreads = 32;
/// Bodies above kMaxRequestBytes are refused with a 400 by the parser; far larger ones are not
/// even read (and get the same answer).
constexpr std::size_t kPayloadLimitBytes = 1 << 20;

bool is_loopback(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1";
}

}  // namespace

void ServerOptions::validate() const {
  require(port >= 0 && port <= 65535, "--port must be in [0, 65535], got ", port);
  require(is_loopback(host) || !token.empty(), "--host ", host,
          " is not the loopback address: give a --token so that only you can steer the robot");
  require(token.find_first_of(" ;,\"\r\n") == std::string::npos,
          "--token must not contain spaces, quotes, commas or semicolons");
  require(std::filesystem::exists(web_root + "/page/index.html"), "web root '", web_root,
          "' has no page/index.html (set --web-root or ILOSA_WEB_ROOT)");
  require(std::filesystem::exists(web_root + "/node_modules/three/build/three.module.js"),
          "web root '", web_root,
          "' has no node_modules/three (run `npm ci` in it; scripts/setup.sh does)");
}

class TeachServer::Impl {
 public:
  Impl(std::unique_ptr<session::TeachingSession> s, session::SessionSetup setup_in, ServerOptions o)
      : session(std::move(s)), setup(std::move(setup_in)), options(std::move(o)) {
    options.validate();
    // Only a simulated robot has a world (session_world.hpp), and with it a scene to draw.
    const session::SessionWorld* world = session->world();
    scene = world ? scene_json(world->simulation().scene_contents(), world->task())
                  : nlohmann::json::object();
    take_snapshot();
    loop =
        std::make_unique<RealtimeLoop>(*session, lock, options.speed, [this] { take_snapshot(); });
    if (!options.record_dir.empty()) session::write_recording_setup(options.record_dir, setup);
    routes();
  }

  // Under the session's lock: what the stream and the state requests read without it.
  void take_snapshot() {
    const session::SessionWorld* world = session->world();
    nlohmann::json bodies = world ? body_poses_json(world->simulation()) : nlohmann::json::array();
    {
      std::lock_guard<std::mutex> guard(snapshot_lock);
      snapshot = session->view();
      snapshot_bodies = std::move(bodies);
    }
    snapshot_changed.notify_all();
  }

  nlohmann::json state_now(bool with_frame, LinkPoses* links) {
    session::SessionView view;
    nlohmann::json bodies;
    {
      std::lock_guard<std::mutex> guard(snapshot_lock);
      view = snapshot;
      bodies = snapshot_bodies;
    }
    nlohmann::json out = state_json(view, loop->stats());
    const std::string b = busy.load() ? busy.load() : "";
    out["busy"] = b;
    {
      std::lock_guard<std::mutex> guard(arbiter_lock);
      out["controller"] = arbiter.holder(now_s());
    }
    if (with_frame) {
      out["links"] = links->at(view.robot.q_rad);
      out["bodies"] = bodies;
    }
    return out;
  }

  double now_s() const { return std::chrono::duration<double>(Clock::now() - started).count(); }

  bool authorised(const httplib::Request& req) const {
    if (options.token.empty()) return true;
    if (req.has_param("token") && req.get_param_value("token") == options.token) return true;
    if (req.get_header_value("Authorization") == "Bearer " + options.token) return true;
    const std::string cookie = req.get_header_value("Cookie");
    return cookie.find("ilosa_token=" + options.token) != std::string::npos;
  }

  std::string client_of(const httplib::Request& req) const {
    const std::string id = req.get_header_value("X-Ilosa-Client");
    return id.empty() ? std::string("api") : id.substr(0, 64);
  }

  // Control, flood guard, then the inputs one by one under the session's lock; the HTTP status
  // and the reply (or the error).
  int apply_inputs(const std::string& client, const std::vector<session::SessionInput>& inputs,
                   nlohmann::json& reply) {
    ControlArbiter::Verdict verdict;
    std::string holder;
    {
      std::lock_guard<std::mutex> guard(arbiter_lock);
      verdict = arbiter.request(client, now_s());
      holder = arbiter.holder(now_s());
    }
    if (verdict == ControlArbiter::Verdict::kOtherHasControl) {
      reply = {{"error", "another client (" + holder +
                             ") has control; this one watches read-only until it has been "
                             "silent for 10 s"}};
      return 409;
    }
    if (verdict == ControlArbiter::Verdict::kTooManyRequests) {
      reply = {{"error", "too many requests: at most 200 per second"}};
      return 429;
    }
    const bool training = inputs.size() == 1 && inputs[0].kind == session::InputKind::kCommand &&
                          inputs[0].command == session::SessionCommand::kTrain;
    if (training) busy = "training";
    int status = 200;
    try {
      std::lock_guard<std::mutex> guard(lock);
      for (const auto& in : inputs) {
        session->input(in);
        if (in.kind == session::InputKind::kCommand &&
            in.command == session::SessionCommand::kSave && !options.record_dir.empty())
          checkpoint_recording();
      }
      take_snapshot();
      reply = {{"ok", true},
               {"phase", session::phase_name(session->phase())},
               {"notice", session->view().notice}};
    } catch (const InvalidInput& e) {
      reply = {{"error", e.what()}};
      status = 400;
    } catch (const NumericalError& e) {
      reply = {{"error", std::string("numerical failure: ") + e.what()}};
      status = 500;
    }
    busy = nullptr;
    return status;
  }

  void apply(const httplib::Request& req, httplib::Response& res,
             const std::vector<session::SessionInput>& inputs) {
    nlohmann::json reply;
    const int status = apply_inputs(client_of(req), inputs, reply);
    send_json(res, status, reply);
  }

  // Under the session's lock: the log so far, ended at this tick, and the model, so that the
  // recording replays to the model just saved even if the process is killed later.
  void checkpoint_recording() {
    session::EventLog log = session->log();
    if (!log.ended()) log.add_end(session->tick(), session->view().time_s);
    log.write(options.record_dir + "/events.csv");
    if (session->learner())
      learners::save_model(*session->learner(), options.record_dir + "/model.json");
  }

  nlohmann::json field_now() {
    long version = 0;
    Eigen::Vector3d tcp;
    {
      std::lock_guard<std::mutex> guard(snapshot_lock);
      version = snapshot.model_version;
      tcp = snapshot.robot.p_WE_m;
    }
    std::lock_guard<std::mutex> guard(field_lock);
    if (!field.has(version)) {
      std::unique_ptr<learners::LearnerState> state;
      learners::LearnerConfig config;
      {
        std::lock_guard<std::mutex> session_guard(lock);
        if (session->learner() == nullptr) return nullptr;
        state = std::make_unique<learners::LearnerState>(session->learner()->state());
        config = session->learner()->config();
        version = session->view().model_version;
      }
      field.set_model(config, *state, version);
    }
    return field.at(tcp);
  }

  void stream(httplib::Response& res) {
    auto links = std::make_shared<LinkPoses>();
    auto last_sent = std::make_shared<std::pair<long, std::string>>(-1, "");
    auto next_send = std::make_shared<Clock::time_point>(Clock::now());
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, links, last_sent, next_send](std::size_t, httplib::DataSink& sink) {
          if (stopping) return false;
          // A tick's state at most every kStreamPeriodS; an input's effect at once, without
          // waiting for the period (the key round trip would otherwise carry up to a period).
          {
            std::unique_lock<std::mutex> guard(snapshot_lock);
            snapshot_changed.wait_until(guard, *next_send, [&] {
              return stopping || snapshot.last_input != last_sent->second;
            });
            snapshot_changed.wait_for(guard, std::chrono::milliseconds(200), [&] {
              return stopping || snapshot.tick != last_sent->first ||
                     snapshot.last_input != last_sent->second;
            });
            *last_sent = {snapshot.tick, snapshot.last_input};
          }
          if (stopping) return false;
          *next_send = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(kStreamPeriodS));
          const std::string event = "data: " + state_now(true, links.get()).dump() + "\n\n";
          return sink.write(event.data(), event.size()) && !stopping;
        });
  }

  void routes() {
    http.new_task_queue = [] { return new httplib::ThreadPool(kWorkerThreads); };
    http.set_payload_max_length(kPayloadLimitBytes);
    // Small JSON answers and stream events go out at once (no Nagle delay against delayed ACKs).
    http.set_tcp_nodelay(true);
    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (authorised(req)) return httplib::Server::HandlerResponse::Unhandled;
      send_error(res, 401, "this session needs its token (?token=… or Authorization: Bearer …)");
      return httplib::Server::HandlerResponse::Handled;
    });
    http.set_error_handler([](const httplib::Request&, httplib::Response& res) {
      if (!res.body.empty()) return;
      if (res.status == 413) {
        send_error(res, 400, "body: larger than 1 MiB; at most 4096 bytes are accepted");
      } else if (res.status == 404) {
        send_error(res, 404, "no such page or route");
      } else {
        send_error(res, res.status, "HTTP error " + std::to_string(res.status));
      }
    });
    http.Get("/", [this](const httplib::Request& req, httplib::Response& res) {
      serve_file(options.web_root, "index.html", res);
      if (!options.token.empty() && req.has_param("token"))
        res.set_header("Set-Cookie",
                       "ilosa_token=" + options.token + "; Path=/; HttpOnly; SameSite=Strict");
    });
    http.Get(R"(/static/([A-Za-z0-9_./-]+))",
             [this](const httplib::Request& req, httplib::Response& res) {
               serve_file(options.web_root, req.matches[1], res);
             });
    http.Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
      send_json(res, 200, state_now(false, nullptr));
    });
    http.Get("/api/frame", [this](const httplib::Request&, httplib::Response& res) {
      LinkPoses links;
      send_json(res, 200, state_now(true, &links));
    });
    http.Get("/api/scene", [this](const httplib::Request&, httplib::Response& res) {
      send_json(res, 200, scene);
    });
    http.Get("/api/field", [this](const httplib::Request&, httplib::Response& res) {
      send_json(res, 200, field_now());
    });
    http.Get("/api/stream",
             [this](const httplib::Request&, httplib::Response& res) { stream(res); });
    http.Post("/api/command", [this](const httplib::Request& req, httplib::Response& res) {
      try {
        apply(req, res, {parse_command_request(req.body)});
      } catch (const InvalidInput& e) {
        send_error(res, 400, e.what());
      }
    });
    http.Post("/api/input", [this](const httplib::Request& req, httplib::Response& res) {
      try {
        apply(req, res, parse_input_request(req.body));
      } catch (const InvalidInput& e) {
        send_error(res, 400, e.what());
      }
    });
  }

  std::unique_ptr<session::TeachingSession> session;
  session::SessionSetup setup;
  ServerOptions options;
  std::mutex lock;  // every call into the session
  std::unique_ptr<RealtimeLoop> loop;
  httplib::Server http;
  std::thread http_thread;
  nlohmann::json scene;
  Clock::time_point started = Clock::now();

  std::mutex snapshot_lock;
  std::condition_variable snapshot_changed;
  session::SessionView snapshot;
  nlohmann::json snapshot_bodies;

  std::atomic<const char*> busy{nullptr};
  std::atomic<bool> stopping{false};
  std::mutex arbiter_lock;
  ControlArbiter arbiter;
  std::mutex field_lock;
  FieldSlice field;
  bool stopped = false;
};

TeachServer::TeachServer(std::unique_ptr<session::TeachingSession> session,
                         session::SessionSetup setup, ServerOptions options)
    : impl_(std::make_unique<Impl>(std::move(session), std::move(setup), std::move(options))) {}

TeachServer::~TeachServer() { stop(); }

void TeachServer::start() {
  Impl& m = *impl_;
  if (m.options.port == 0) {
    port_ = m.http.bind_to_any_port(m.options.host);
    require(port_ > 0, "cannot listen on ", m.options.host);
  } else {
    require(m.http.bind_to_port(m.options.host, m.options.port), "cannot listen on ",
            m.options.host, ":", m.options.port, " (in use? try --port)");
    port_ = m.options.port;
  }
  m.loop->start();
  m.http_thread = std::thread([&m] { m.http.listen_after_bind(); });
}

void TeachServer::stop() {
  Impl& m = *impl_;
  if (m.stopped) return;
  m.stopped = true;
  m.stopping = true;
  m.snapshot_changed.notify_all();
  m.http.stop();
  if (m.http_thread.joinable()) m.http_thread.join();
  m.loop->stop();
  std::lock_guard<std::mutex> guard(m.lock);
  m.session->finish_log();
  if (!m.options.record_dir.empty())
    session::write_recording_state(m.options.record_dir, *m.session);
}

bool TeachServer::local_input(const std::string& client,
                              const std::vector<session::SessionInput>& inputs,
                              std::string& error) {
  nlohmann::json reply;
  const bool ok = impl_->apply_inputs(client, inputs, reply) == 200;
  error = ok ? std::string() : reply.value("error", std::string());
  return ok;
}

std::string TeachServer::url() const {
  const std::string host = impl_->options.host.find(':') != std::string::npos
                               ? "[" + impl_->options.host + "]"
                               : impl_->options.host;
  std::string out = "http://" + host + ":" + std::to_string(port_) + "/";
  if (!impl_->options.token.empty()) out += "?token=" + impl_->options.token;
  return out;
}

}  // namespace ilosa::teach
