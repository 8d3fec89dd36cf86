#include "report/dependency_versions.hpp"

#include <cstdio>
#include <memory>

namespace ilosa::report {
namespace {

// dpkg-query prints the version of an installed package; an empty answer means not installed.
std::string package_version(const std::string& package) {
  const std::string command = "dpkg-query -W -f='${Version}' " + package + " 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "unknown (no dpkg-query)";
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe.get()) != nullptr) out += buffer;
  return out.empty() ? "not installed" : out;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> dependency_versions() {
  // The package names of scripts/debian-packages.txt that carry the libraries the code uses.
  static const char* const kPackages[] = {
      "libeigen3-dev",
      "libnlopt-cxx-dev",
      "libceres-dev",
      "libsuitesparse-dev",
      "libsimbody-dev",
      "libopencv-core-dev",
      "libopenblas-dev",
      "libyaml-cpp-dev",
      "nlohmann-json3-dev",
      "libcli11-dev",
      "g++",
  };
  std::vector<std::pair<std::string, std::string>> out;
  for (const char* package : kPackages) out.emplace_back(package, package_version(package));
  out.emplace_back("compiler (this build)", __VERSION__);
  return out;
}

}  // namespace ilosa::report
