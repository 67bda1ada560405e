#pragma once
// An offscreen OpenGL context on OSMesa (llvmpipe or softpipe, no X server). One context
// per thread; it draws straight into an Image, top row first.

#include "edi/render/png.hpp"

#include <memory>
#include <stdexcept>
#include <string>

namespace edi::render {

/// Rendering cannot start (an unsupported GALLIUM_DRIVER, no context). The CLI reports it
/// as bad input: one line, exit 2.
class RenderError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Throws RenderError when GALLIUM_DRIVER names a driver other than llvmpipe or softpipe
/// (an unknown one crashes inside OSMesaCreateContextExt).
void check_gallium_driver();

class GlContext {
public:
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  /// Makes this context current on the calling thread, drawing into `target`: the GL frame
  /// is the left `width()` columns of an image `image_width` wide (0: as wide as the
  /// context; the rest is left as it was, for a panel drawn on the CPU), top row first.
  /// `target` is resized when it has another size. llvmpipe copies its frame there when
  /// the drawing is finished (finish()), so no second copy of the frame is made.
  void bind(Image& target, int image_width = 0);
  /// Finishes drawing into the bound image and lets go of it.
  void finish();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace edi::render
