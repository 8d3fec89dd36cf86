#pragma once
// Checks on the files a subcommand is about to write, made before any work starts: an output
// that is one of the command's inputs (`train --demo d.csv --out d.csv`) would destroy the input
// with no way back, and an output in a missing or read-only folder would be found only after
// minutes of training.
#include <string>
#include <utility>
#include <vector>

namespace ilosa::app {

/// A command-line file argument: the option's name (as the user typed it) and the path.
struct FileArgument {
  std::string option;
  std::string path;
};

/// Throws InvalidInput if `output` names the same file as one of `inputs` (also through another
/// spelling of the path or a link), or as another of `outputs` listed before it.
void require_distinct_files(const std::vector<FileArgument>& inputs,
                            const std::vector<FileArgument>& outputs);

/// Throws InvalidInput naming the option and the path if the file cannot be created or replaced:
/// its folder is missing, is not a folder, or is not writable, or the path is a folder.
void require_writable_file(const FileArgument& output);

/// Throws InvalidInput naming the option and the path if the output folder can be neither used
/// nor created: the path is a file, or no folder can be created in its nearest existing
/// ancestor. Leaves nothing behind (the check's own probe folder is removed at once), so that a
/// command refused later leaves no empty folder.
void require_creatable_folder(const FileArgument& output);

}  // namespace ilosa::app
