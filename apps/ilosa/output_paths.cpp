#include "ilosa/output_paths.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <unistd.h>

#include "common/errors.hpp"

namespace ilosa::app {
namespace {

namespace fs = std::filesystem;

bool same_file(const std::string& a, const std::string& b) {
  std::error_code error;
  if (fs::exists(a, error) && fs::exists(b, error)) return fs::equivalent(a, b, error);
  // An output that does not exist yet can still be another output's path spelled differently.
  return fs::weakly_canonical(a, error) == fs::weakly_canonical(b, error);
}

}  // namespace

void require_distinct_files(const std::vector<FileArgument>& inputs,
                            const std::vector<FileArgument>& outputs) {
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    for (const auto& input : inputs) {
      require(!same_file(outputs[o].path, input.path), outputs[o].option, " '", outputs[o].path,
              "' is the same file as the input ", input.option, " '", input.path,
              "': writing it would destroy the input; choose another output path");
    }
    for (std::size_t earlier = 0; earlier < o; ++earlier) {
      require(!same_file(outputs[o].path, outputs[earlier].path), outputs[o].option, " '",
              outputs[o].path, "' is the same file as ", outputs[earlier].option, " '",
              outputs[earlier].path, "': each output needs its own path");
    }
  }
}

void require_writable_file(const FileArgument& output) {
  std::error_code error;
  const fs::path path(output.path);
  require(!output.path.empty(), output.option, ": the path is empty");
  require(!fs::is_directory(path, error), output.option, " '", output.path,
          "' is a folder, not a file");
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  require(fs::is_directory(folder, error), output.option, " '", output.path, "': the folder '",
          folder.string(), "' does not exist");
  require(::access(folder.c_str(), W_OK | X_OK) == 0, output.option, " '", output.path,
          "': the folder '", folder.string(), "' is not writable");
}

void require_creatable_folder(const FileArgument& output) {
  std::error_code error;
  require(!output.path.empty(), output.option, ": the path is empty");
  fs::path existing = fs::absolute(output.path, error);
  while (!fs::exists(existing, error) && existing.has_relative_path())
    existing = existing.parent_path();
  require(fs::is_directory(existing, error), output.option, " '", output.path, "': '",
          existing.string(), "' is a file, not a folder");
  // access() says yes to root everywhere and knows nothing of /proc or read-only mounts: make
  // (and remove) a folder where the output's first missing folder would go.
  std::string probe = (existing / ".ilosa-probe-XXXXXX").string();
  const bool can_create = ::mkdtemp(probe.data()) != nullptr;
  if (can_create) ::rmdir(probe.c_str());
  require(can_create, output.option, " '", output.path, "': cannot create a folder in '",
          existing.string(), "' (", std::strerror(errno), ")");
}

}  // namespace ilosa::app
