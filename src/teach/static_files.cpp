#include "teach/static_files.hpp"

#include <httplib.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ilosa::teach {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// cpp-httplib compresses text/* (with Brotli when the browser accepts it), which takes seconds
// for three.js on a loaded machine: scripts go out uncompressed under a JavaScript MIME type it
// does not compress (a valid one for module scripts; it is local traffic).
std::string content_type(const std::string& name) {
  if (ends_with(name, ".html")) return "text/html; charset=utf-8";
  if (ends_with(name, ".js")) return "application/x-javascript; charset=utf-8";
  if (ends_with(name, ".css")) return "text/css; charset=utf-8";
  if (ends_with(name, ".png")) return "image/png";
  return "application/octet-stream";
}

// The file a URL name maps to, or "" if it is not one the page may load.
std::string resolve(const std::string& root, const std::string& name) {
  if (name.find("..") != std::string::npos || name.empty() || name[0] == '/') return "";
  if (name.rfind("three/addons/", 0) == 0)
    return root + "/node_modules/three/examples/jsm/" + name.substr(13);
  if (name.rfind("three/", 0) == 0) return root + "/node_modules/three/build/" + name.substr(6);
  if (name.find('/') != std::string::npos) return "";
  if (ends_with(name, ".html") || ends_with(name, ".js") || ends_with(name, ".css"))
    return root + "/page/" + name;
  return "";
}

}  // namespace

void serve_file(const std::string& web_root, const std::string& name, httplib::Response& res) {
  const std::string path = resolve(web_root, name);
  std::ifstream in(path, std::ios::binary);
  if (path.empty() || !std::filesystem::is_regular_file(path) || !in) {
    res.status = 404;
    res.set_content("{\"error\": \"no such file: " + name + "\"}",
                    "application/json; charset=utf-8");
    return;
  }
  std::ostringstream data;
  data << in.rdbuf();
  res.set_header("Cache-Control", "no-cache");
  res.set_content(data.str(), content_type(name).c_str());
}

std::string default_web_root() {
  if (const char* env = std::getenv("ILOSA_WEB_ROOT")) return env;
  return ILOSA_WEB_DIR;
}

}  // namespace ilosa::teach
