#include "common/atomic_file.hpp"

#include <signal.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include "common/errors.hpp"

namespace ilosa {
namespace {

namespace fs = std::filesystem;

/// True if `text` is a process id whose process no longer exists (a write it began was killed).
bool is_dead_process_id(const std::string& text) {
  if (text.empty() || text.size() > 9 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    return false;
  }
  const auto pid = static_cast<pid_t>(std::stol(text));
  return pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH;
}

/// Removes `PATH.tmp.<pid>` files that a killed writer of `path` left behind. A temporary file
/// of a live process (another writer right now) is left alone; errors are ignored, since a
/// stale file costs only disk space and must not fail the write that is under way.
void remove_stale_temporaries(const std::string& path) {
  std::error_code error;
  const fs::path target(path);
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = target.filename().string() + ".tmp.";
  for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) == 0 &&
        is_dead_process_id(name.substr(prefix.size()))) {
      fs::remove(it->path(), error);
      error.clear();
    }
  }
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& contents) {
  remove_stale_temporaries(path);
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  require(file != nullptr, "cannot write '", path, "': ", std::strerror(errno));
  const bool written = std::fwrite(contents.data(), 1, contents.size(), file) == contents.size();
  const bool flushed = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const bool closed = std::fclose(file) == 0;
  if (!(written && flushed && closed)) {
    std::remove(temporary.c_str());
    throw InvalidInput(detail::concat("cannot write '", path, "': ", std::strerror(errno)));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw InvalidInput(detail::concat("cannot replace '", path, "': ", reason));
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  require(static_cast<bool>(in), "cannot read file '", path, "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace ilosa
