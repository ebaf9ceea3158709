// Keeping a written glTF's buffers the size of their live data: what the writer replaced leaves
// the file, and everything else keeps its index.
#pragma once
#include <vector>

#include <tiny_gltf.h>

namespace sk {

// Inputs: model. Output: per accessor, how many references meshes, skins and animations hold.
std::vector<int> accessor_uses(const tinygltf::Model& model);

// Inputs: model. Output: per buffer view, how many references accessors and images hold.
std::vector<int> view_uses(const tinygltf::Model& model);

// Inputs: the model as read (`before`) and as written (`model`, every buffer embedded), views the
// reader released (compressed streams it decoded). Output: accessors and views the write stopped
// using, and the released views, are removed (references renumbered) when no
// extension in extensionsUsed may refer to them by index, else kept; then each buffer is packed:
// bytes no view covers are dropped, views keep their index, order and alignment, buffers no view
// uses are removed. Buffers are left as they are while a buffer view carries an extension (its
// data may be addressed by byte offset).
void drop_replaced_data(const tinygltf::Model& before, tinygltf::Model& model, const std::vector<int>& released);

}  // namespace sk
