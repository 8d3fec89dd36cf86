#pragma once
// JSON answers of the page's servers (teach_server, view_server); included by their .cpp files
// only, so that cpp-httplib stays out of the library's headers.
#include <httplib.h>

#include <string>

#include <nlohmann/json.hpp>

namespace ilosa::teach {

inline void send_json(httplib::Response& res, int status, const nlohmann::json& body) {
  res.status = status;
  // With the charset, cpp-httplib does not compress it: a few hundred bytes, sent at once.
  res.set_content(body.dump(), "application/json; charset=utf-8");
}

inline void send_error(httplib::Response& res, int status, const std::string& message) {
  send_json(res, status, {{"error", message}});
}

}  // namespace ilosa::teach
