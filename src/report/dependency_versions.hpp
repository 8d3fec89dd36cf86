#pragma once
// The versions of the libraries a report was computed with, as the package manager knows them
// (the project builds on Debian 12 packages only, scripts/debian-packages.txt).
#include <string>
#include <utility>
#include <vector>

namespace ilosa::report {

/// (package, version) of each design library and of the compiler; "not installed" or
/// "unknown (no dpkg-query)" where the package manager cannot tell.
std::vector<std::pair<std::string, std::string>> dependency_versions();

}  // namespace ilosa::report
