#pragma once
// The playback front end (`ilosa view --run RUN_DIR`, docs/teach.md): the teaching page in its
// view mode, on 127.0.0.1, playing a recorded run (RunPlayback) with a time slider. Routes:
// `/` and `/static/…` (the page), `GET /api/scene` (the task's scene plus `view`: the run's
// summary), `GET /api/frame?row=N`, `GET /api/field?row=N`.
#include <memory>
#include <string>

#include "teach/run_playback.hpp"

namespace ilosa::teach {

class ViewServer {
 public:
  /// `port` 0: any free port. Throws InvalidInput if it cannot listen.
  ViewServer(std::unique_ptr<RunPlayback> run, std::string web_root, int port);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  void start();
  void stop();  ///< idempotent
  int port() const { return port_; }
  std::string url() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
};

}  // namespace ilosa::teach
