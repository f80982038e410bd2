#include "render/canvas.h"

#include <cairo-svg.h>

#include <stdexcept>

namespace mamp::render {

namespace {
constexpr double kMarginPixels = 24.0;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

Canvas::Canvas(const Aabb2& area, double pixelsPerUnit, const std::string& path)
    : path_(path), svg_(endsWith(path, ".svg")), scale_(pixelsPerUnit) {
  const double width = area.width() * scale_ + 2 * kMarginPixels;
  const double height = area.height() * scale_ + 2 * kMarginPixels;
  surface_ = svg_ ? cairo_svg_surface_create(path.c_str(), width, height)
                  : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(width),
                                               static_cast<int>(height));
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
    throw OutputFileError(path + ": cannot create the drawing surface: " +
                          cairo_status_to_string(cairo_surface_status(surface_)));
  cr_ = cairo_create(surface_);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
  // Workspace coordinates: y up, origin at the area's lower-left corner inside the margin.
  cairo_translate(cr_, kMarginPixels, height - kMarginPixels);
  cairo_scale(cr_, scale_, -scale_);
  cairo_translate(cr_, -area.min.x(), -area.min.y());
}

Canvas::~Canvas() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) cairo_surface_destroy(surface_);
}

void Canvas::finish() {
  if (finished_) return;
  finished_ = true;
  cairo_surface_flush(surface_);
  if (!svg_) {
    const cairo_status_t status = cairo_surface_write_to_png(surface_, path_.c_str());
    if (status != CAIRO_STATUS_SUCCESS)
      throw OutputFileError(path_ +
                            ": cannot write the PNG file: " + cairo_status_to_string(status));
  }
  cairo_surface_finish(surface_);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
    throw OutputFileError(path_ + ": cannot write the file: " +
                          cairo_status_to_string(cairo_surface_status(surface_)));
}

}  // namespace mamp::render
