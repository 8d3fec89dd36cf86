#include "teach/view_server.hpp"

#include <cerrno>
#include <cstdlib>
#include <thread>

#include "common/errors.hpp"
#include "teach/http_json.hpp"
#include "teach/static_files.hpp"

namespace ilosa::teach {
namespace {

constexpr const char* kHost = "127.0.0.1";

// The `row` query parameter: an integer in the run's range.
Eigen::Index row_of(const httplib::Request& req, Eigen::Index rows) {
  require(req.has_param("row"), "query: 'row' is missing (e.g. ?row=0)");
  const std::string text = req.get_param_value("row");
  errno = 0;
  char* end = nullptr;
  const long long row = std::strtoll(text.c_str(), &end, 10);
  require(!text.empty() && end == text.c_str() + text.size() && errno == 0, "query: row '", text,
          "' is not an integer");
  require(row >= 0 && row < rows, "query: row ", row, " is outside [0, ", rows - 1, "]");
  return static_cast<Eigen::Index>(row);
}

}  // namespace

class ViewServer::Impl {
 public:
  Impl(std::unique_ptr<RunPlayback> r, std::string root, int p)
      : run(std::move(r)), web_root(std::move(root)), port(p) {
    require(port >= 0 && port <= 65535, "--port must be in [0, 65535], got ", port);
    scene = run->scene();
    scene["view"] = run->summary();
    http.set_error_handler([](const httplib::Request&, httplib::Response& res) {
      if (!res.body.empty()) return;
      send_error(res, res.status,
                 res.status == 404 ? std::string("no such page or route")
                                   : "HTTP error " + std::to_string(res.status));
    });
    http.Get("/", [this](const httplib::Request&, httplib::Response& res) {
      serve_file(web_root, "index.html", res);
    });
    http.Get(R"(/static/([A-Za-z0-9_./-]+))",
             [this](const httplib::Request& req, httplib::Response& res) {
               serve_file(web_root, req.matches[1], res);
             });
    http.Get("/api/scene", [this](const httplib::Request&, httplib::Response& res) {
      send_json(res, 200, scene);
    });
    http.Get("/api/frame", [this](const httplib::Request& req, httplib::Response& res) {
      answer(res, [&] { return run->frame(row_of(req, run->rows())); });
    });
    http.Get("/api/field", [this](const httplib::Request& req, httplib::Response& res) {
      answer(res, [&] { return run->field(row_of(req, run->rows())); });
    });
  }

  template <typename F>
  static void answer(httplib::Response& res, F&& make) {
    try {
      send_json(res, 200, make());
    } catch (const InvalidInput& e) {
      send_error(res, 400, e.what());
    }
  }

  std::unique_ptr<RunPlayback> run;
  std::string web_root;
  int port;
  nlohmann::json scene;
  httplib::Server http;
  std::thread thread;
};

ViewServer::ViewServer(std::unique_ptr<RunPlayback> run, std::string web_root, int port)
    : impl_(std::make_unique<Impl>(std::move(run), std::move(web_root), port)) {}

ViewServer::~ViewServer() { stop(); }

void ViewServer::start() {
  Impl& m = *impl_;
  if (m.port == 0) {
    port_ = m.http.bind_to_any_port(kHost);
    require(port_ > 0, "cannot listen on ", kHost);
  } else {
    require(m.http.bind_to_port(kHost, m.port), "cannot listen on ", kHost, ":", m.port,
            " (in use? try --port)");
    port_ = m.port;
  }
  m.thread = std::thread([&m] { m.http.listen_after_bind(); });
}

void ViewServer::stop() {
  if (!impl_) return;
  impl_->http.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

std::string ViewServer::url() const {
  return std::string("http://") + kHost + ":" + std::to_string(port_) + "/";
}

}  // namespace ilosa::teach
