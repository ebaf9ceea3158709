// Compiles the system tinygltf header's implementation into the instrumented fuzz core (the
// regular build links Debian's shared libtinygltf instead). No code of tinygltf is copied here.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
