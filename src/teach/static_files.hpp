#pragma once
// The page's files, served by the program itself (no network at run time): the page from the
// web folder and three.js from its node_modules (installed by `npm ci`, pinned by the lock).
#include <string>

namespace httplib {
struct Response;
}

namespace ilosa::teach {

/// Answers `name` (a path below the page's URL /static/) with the file it maps to: index.html,
/// *.js and *.css of the web folder, `three/…` (three.module.js, three.core.js and the addons
/// under examples/jsm). Anything else, or a path with "..", is a 404.
void serve_file(const std::string& web_root, const std::string& name, httplib::Response& res);

/// The web folder: $ILOSA_WEB_ROOT, else the source tree's web/ (compiled in).
std::string default_web_root();

}  // namespace ilosa::teach
