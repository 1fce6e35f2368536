#pragma once
// Files are written to a temporary beside the target, flushed, then renamed over it, so a
// crash or a kill never leaves a half-written file and never destroys the previous version.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace mlei {

/// Writes through `writer` into a temporary file, then renames it to `path`. Throws Error
/// (naming the path) if the file cannot be written; the previous file, if any, is kept then.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& writer,
                           bool binary = false);
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace mlei
