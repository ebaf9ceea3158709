// Shared pieces of the libFuzzer harnesses: a private scratch folder for inputs the loaders read
// by path, and the invariants every successfully loaded document must satisfy.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/mesh/document.h"

namespace sk::fuzz {

// Writes the bytes to <scratch folder>/<file_name> and returns the path. The folder is private to
// this process (created on first use, under /dev/shm or $TMPDIR).
std::string write_scratch_file(const std::string& file_name, const uint8_t* data, size_t size);

// Aborts (a crash libFuzzer reports) when a loaded document breaks an invariant: a topology, rest
// and sculpt row counts equal to the vertex count, every coordinate finite.
void check_document(const Document& doc);

// Loads `path` with sk::load_document: a document must satisfy check_document(), an sk::Error must
// name the file (contain `name_fragment`), and any other exception aborts.
void check_load(const std::string& path, const std::string& name_fragment);

// Aborts with the message: for exceptions other than sk::Error, which the front ends would not
// turn into the one-line "file: problem" message.
[[noreturn]] void fail(const std::string& what);

}  // namespace sk::fuzz
