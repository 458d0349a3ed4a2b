#pragma once
/// \file offscreen_context.hpp  An off-screen OpenGL context through OSMesa (software rendering,
///                              no display, no GPU) whose pixels a cv::Mat views in place.

#include <GL/osmesa.h>
// osmesa.h includes GL/gl.h.

#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "tdflutter/core/error.hpp"

namespace tdflutter::render {

/// RAII OSMesa context with an RGBA colour buffer of width × height; current on the thread that
/// made it (OSMesa contexts are per thread). Legacy (compatibility) GL is used: immediate-mode
/// triangles with per-vertex colours are all the scene needs, and llvmpipe runs them fast.
class offscreen_context {
 public:
  offscreen_context(int width, int height) : width_(width), height_(height) {
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
      throw invalid_input("offscreen_context: size " + std::to_string(width) + " x " + std::to_string(height) +
                          " outside 1..16384");
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    if (context_ == nullptr) throw invalid_input("offscreen_context: OSMesaCreateContextExt failed (is Mesa's OSMesa installed?)");
    buffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    make_current();
  }
  offscreen_context(const offscreen_context&) = delete;
  offscreen_context& operator=(const offscreen_context&) = delete;
  ~offscreen_context() {
    if (context_ != nullptr) OSMesaDestroyContext(context_);
  }

  void make_current() {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
      throw invalid_input("offscreen_context: OSMesaMakeCurrent failed");
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 at the top, as cv::Mat
  }

  /// The finished frame's 8-bit RGBA pixels in place (no copy): valid until the next drawing.
  [[nodiscard]] cv::Mat pixels() {
    glFinish();
    return {height_, width_, CV_8UC4, buffer_.data()};
  }

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] static std::string renderer() {
    const auto* r = glGetString(GL_RENDERER);
    return r != nullptr ? reinterpret_cast<const char*>(r) : "unknown";
  }

 private:
  int width_, height_;
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace tdflutter::render
