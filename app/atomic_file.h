// Writing any output file (images, JSON, CSV, HTML) so that it appears complete under its name or
// not at all, and checking output paths before a run starts: the file helpers every command shares.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace oitref {

// Runs write(tmp) on a temporary file beside `file`, then renames it to `file`; removes it if
// anything fails, with an error naming `file`. Refuses first, with SceneError, when `file` is
// a file this run read (scenes/input_file.h): an output never replaces an input.
void writeAtomically(const std::filesystem::path& file,
                     const std::function<void(const std::filesystem::path&)>& write);

// Writes `text` to `file` atomically.
void writeTextFile(const std::filesystem::path& file, const std::string& text);

// `path` absolute and lexically normal, without a trailing separator: "out/", "out/." and
// "out" are one path.
std::filesystem::path normalPath(const std::filesystem::path& path);

// Checks, before any work, that `file` can be written later: it names a file (not a folder)
// whose folder exists and is writable, or whose folder is `madeLater` (the run's --out, which it
// creates). Throws InputError starting with `what` otherwise.
void checkWritableFile(const std::filesystem::path& file, const std::string& what,
                       const std::optional<std::filesystem::path>& madeLater = std::nullopt);

}  // namespace oitref
