#pragma once
// The HTTP front end of a teaching session (`ilosa teach`, docs/teach.md): cpp-httplib serves the
// page and its three.js from the web folder, the JSON API (state, scene, field, command, input)
// and a server-sent-event stream of the state, while a RealtimeLoop steps the simulated robot.
//
//   TeachServer server(std::move(session), setup, options);
//   server.start();                  // binds (throws InvalidInput if it cannot), serves, runs
//   std::cout << server.url();       // http://127.0.0.1:8080/
//   …                                // until Ctrl-C
//   server.stop();                   // ends the log, writes the recording
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "session/recording.hpp"
#include "session/teaching_session.hpp"

namespace httplib {
class Server;
}

namespace ilosa::teach {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;         ///< 0: any free port
  std::string token;       ///< required on every request when not empty
  std::string web_root;    ///< the folder with index.html, teach.js and node_modules/three
  std::string record_dir;  ///< events.csv and the final model go here when not empty
  double speed = 1.0;      ///< simulated seconds per wall-clock second
  /// Rejects a non-loopback host without a token, a bad port, a missing web root.
  void validate() const;
};

class TeachServer {
 public:
  TeachServer(std::unique_ptr<session::TeachingSession> session, session::SessionSetup setup,
              ServerOptions options);
  ~TeachServer();
  TeachServer(const TeachServer&) = delete;
  TeachServer& operator=(const TeachServer&) = delete;

  void start();
  /// Idempotent: stops serving and stepping, ends the log and writes the recording.
  void stop();
  int port() const { return port_; }
  /// Inputs from a device of this machine (the 3-D mouse) as client `client`, under the same
  /// rules as a request (control, flood guard); false with `error` when refused.
  bool local_input(const std::string& client, const std::vector<session::SessionInput>& inputs,
                   std::string& error);
  /// The page's address (with the token when there is one).
  std::string url() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
};

}  // namespace ilosa::teach
