#include "edi/render/gl_context.hpp"

#include <GL/osmesa.h>

#include <GL/gl.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace edi::render {

struct GlContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;
};

void check_gallium_driver() {
  const char* d = std::getenv("GALLIUM_DRIVER");
  if (!d || !*d) return;
  const std::string driver = d;
  if (driver != "llvmpipe" && driver != "softpipe")
    throw RenderError("GALLIUM_DRIVER=" + driver + " is not supported for offscreen rendering; expected llvmpipe or softpipe (or unset)");
}

GlContext::GlContext(int width, int height) : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  check_gallium_driver();
  // llvmpipe's worker threads only add synchronisation for frames this small, and the PNG
  // encoder wants the other core: draw on the calling thread unless the user chose.
  ::setenv("LP_NUM_THREADS", "0", 0);
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192) throw RenderError("image size out of range");
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0,
                         OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw RenderError("cannot create an OSMesa context");
  impl_->buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
  make_current();
}

GlContext::~GlContext() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void GlContext::make_current() {
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw RenderError("cannot make the OSMesa context current");
  if (!glGetString(GL_VERSION)) throw RenderError("OpenGL is not available through OSMesa (is libGL linked before OSMesa?)");
}

Image GlContext::read(int image_width) {
  Image img;
  read_into(img, image_width);
  return img;
}

void GlContext::read_into(Image& img, int image_width) {
  glFinish();
  const int w = std::max(image_width, width_);
  if (img.width != w || img.height != height_ || img.rgba.size() != static_cast<std::size_t>(w) * height_ * 4) img = Image(w, height_);
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  for (int y = 0; y < height_; ++y)  // OSMesa's first row is the bottom of the image
    std::memcpy(img.pixel(0, y), impl_->buffer.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
}

}  // namespace edi::render
