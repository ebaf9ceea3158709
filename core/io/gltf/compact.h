// Dropping glTF data nothing refers to, so vertex data replaced by the writer leaves the file.
#pragma once
#include <tiny_gltf.h>

namespace sk {

// Inputs: a model whose buffers are all embedded. Output: accessors, buffer views and buffers no
// mesh, skin, animation or image refers to are removed, references renumbered, and each
// buffer's remaining views packed (4-byte aligned). Returns false and changes nothing when an
// extension in extensionsUsed might hold references this function does not know about.
bool drop_unused_data(tinygltf::Model& model);

}  // namespace sk
