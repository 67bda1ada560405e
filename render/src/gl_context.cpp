#include "edi/render/gl_context.hpp"

#include <GL/osmesa.h>

#include <GL/gl.h>

#include <algorithm>
#include <cstdlib>

namespace edi::render {

struct GlContext::Impl {
  OSMesaContext ctx = nullptr;
  Image idle;  // bound between frames' targets, so the context never points at freed memory
};

void check_gallium_driver() {
  const char* d = std::getenv("GALLIUM_DRIVER");
  if (!d || !*d) return;
  const std::string driver = d;
  if (driver != "llvmpipe" && driver != "softpipe")
    throw RenderError("GALLIUM_DRIVER=" + driver +
                      " is not supported for offscreen rendering; expected llvmpipe or softpipe (or unset)");
}

GlContext::GlContext(int width, int height) : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  check_gallium_driver();
  // llvmpipe's worker threads only add synchronisation for frames this small, and the PNG
  // encoder wants the other core: draw on the calling thread unless the user chose.
  ::setenv("LP_NUM_THREADS", "0", 0);
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192) throw RenderError("image size out of range");
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_COMPAT_PROFILE,
                         0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw RenderError("cannot create an OSMesa context");
  bind(impl_->idle);  // fails here, at construction, if OSMesa cannot draw
}

GlContext::~GlContext() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void GlContext::bind(Image& target, int image_width) {
  const int w = std::max(image_width, width_);
  if (target.width != w || target.height != height_ || target.rgba.size() != static_cast<std::size_t>(w) * height_ * 4)
    target = Image(w, height_);
  if (!OSMesaMakeCurrent(impl_->ctx, target.rgba.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw RenderError("cannot make the OSMesa context current");
  if (!glGetString(GL_VERSION))
    throw RenderError("OpenGL is not available through OSMesa (is libGL linked before OSMesa?)");
  // The frame's rows are `w` pixels apart in the image, the top one first.
  OSMesaPixelStore(OSMESA_ROW_LENGTH, w);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
}

void GlContext::finish() {
  glFinish();
  bind(impl_->idle, width_);  // the target may be handed on (to an encoder thread) now
}

}  // namespace edi::render
