// Crash-safe file output: data goes to a temporary file in the destination's folder, is fsynced,
// then renamed over the destination, so the path always holds either the old complete file or the
// new complete file — never a half-written one. A writer killed before the rename leaves its
// hidden temporary file (".<name>.sktmp-<pid>-…"); the next write to that path removes it.
#pragma once
#include <functional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

namespace sk {

// Inputs: destination path, a writer that fills the stream. Throws sk::Error naming `path` on
// any failure; the temporary file is removed and the destination left untouched.
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& writer);

// Same, for data already in memory.
void write_file_atomic(const std::string& path, const std::string& bytes);

// Same, for data in pieces written one after another (a big file is never joined in memory).
void write_file_atomic(const std::string& path, std::span<const std::string_view> pieces);

// Whole file as bytes; throws sk::Error naming `path` when it cannot be read.
std::string read_file_bytes(const std::string& path);

// True when a and b name the same existing file (after resolving links).
bool same_file(const std::string& a, const std::string& b);

}  // namespace sk
