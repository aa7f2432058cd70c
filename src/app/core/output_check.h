// Whether an output can be created, checked before the first frame is rendered: a video, a PNG
// sequence or a window screenshot into a folder that cannot take it fails at once, in words, instead
// of after every frame has been rendered.
#pragma once

#include <filesystem>
#include <string>

namespace qs::app {

// "" when a file can be written at `file` (with base::write_file_atomically: a temporary next to it,
// then a rename), otherwise why not, e.g. "the folder out does not exist; create it first (mkdir -p
// out) or give another path" or "the folder /sys is not writable (Permission denied)". The folder is
// tried by creating and removing a temporary file in it, so nothing is left behind. A FIFO or device
// (/dev/stdout) is written in place and is not checked. The caller says what `file` is (--out X: ...).
std::string output_file_problem(const std::filesystem::path& file);

// The same for a folder that the command creates if missing (create_directories): "" when `dir` exists
// and is writable, or when its nearest existing ancestor is a writable folder; creates nothing.
std::string output_folder_problem(const std::filesystem::path& dir);

}  // namespace qs::app
