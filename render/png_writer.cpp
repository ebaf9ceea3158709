// PNG output through Debian's stb_image_write (libstb-dev); the implementation is compiled here.
#include <GLFW/glfw3.h>

#include <string>
#include <vector>

#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "render/mesh_renderer.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wsign-compare"
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace sk::render {

void write_framebuffer_png(const std::string& path, int x, int y, int width, int height) {
  if (width <= 0 || height <= 0) throw Error(path, "nothing to capture (empty framebuffer)");
  std::vector<unsigned char> pixels(static_cast<std::size_t>(width) * height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  // GL rows go bottom-up, PNG rows top-down.
  stbi_flip_vertically_on_write(1);
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &png, width, height, 3, pixels.data(), width * 3))
    throw Error(path, "cannot encode the PNG");
  write_file_atomic(path, png);
}

}  // namespace sk::render
