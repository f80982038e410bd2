// A cairo drawing surface in workspace coordinates (y up), written to PNG or SVG by file name.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include <cairo.h>

#include "mamp/core/aabb.h"

namespace mamp::render {

/// The output file cannot be created or written; the message names the path.
class OutputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Canvas {
 public:
  /// A canvas showing `area` with `pixelsPerUnit` scale plus a margin; `path` decides the
  /// format (".svg" for SVG, anything else PNG).
  Canvas(const Aabb2& area, double pixelsPerUnit, const std::string& path);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* context() const { return cr_; }
  /// The surface drawn on (an image surface unless the path ends in .svg).
  cairo_surface_t* surface() const { return surface_; }
  /// Line widths and font sizes are given in pixels; this converts them to workspace units.
  double pixels(double px) const { return px / scale_; }
  /// Writes the file; throws OutputFileError naming the path when cairo cannot.
  void finish();

 private:
  std::string path_;
  bool svg_;
  double scale_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  bool finished_ = false;
};

}  // namespace mamp::render
