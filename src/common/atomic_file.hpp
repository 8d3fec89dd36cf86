#pragma once
#include <string>

namespace ilosa {

/// Writes `contents` to `path` so that a reader never sees a partial file: the bytes go to a
/// temporary file in the same directory, which is flushed and then renamed over `path`.
/// Throws InvalidInput naming the path if the directory is not writable. Temporary files of
/// `path` that a killed writer left behind (`path.tmp.<pid>` of a process that no longer
/// exists) are removed first.
void write_file_atomically(const std::string& path, const std::string& contents);

/// Reads a whole file; throws InvalidInput naming the path if it cannot be read.
std::string read_file(const std::string& path);

}  // namespace ilosa
