#include "iglic/render/surface.h"

#include <cairo.h>
#include <fontconfig/fontconfig.h>

namespace iglic::render {

double PageLayout::x_of(double x) const {
  return frame.x0 + (x - window.x0) / (window.x1 - window.x0) * (frame.x1 - frame.x0);
}
double PageLayout::y_of(double y) const {
  return frame.y0 + (window.y1 - y) / (window.y1 - window.y0) * (frame.y1 - frame.y0);
}

std::optional<ImageFormat> image_format_from_name(std::string_view name) {
  if (name == "png") return ImageFormat::png;
  if (name == "svg") return ImageFormat::svg;
  if (name == "pdf") return ImageFormat::pdf;
  return std::nullopt;
}

std::optional<ImageFormat> image_format_from_path(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  const std::size_t slash = path.rfind('/');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) {
    return std::nullopt;
  }
  std::string extension(path.substr(dot + 1));
  for (char& c : extension) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return image_format_from_name(extension);
}

std::string_view image_format_name(ImageFormat format) {
  switch (format) {
    case ImageFormat::png: return "png";
    case ImageFormat::svg: return "svg";
    case ImageFormat::pdf: return "pdf";
  }
  return "";
}

void release_process_caches() {
  // Cairo first, since it holds fontconfig patterns; then fontconfig's own configuration.
  cairo_debug_reset_static_data();
  FcFini();
}

}  // namespace iglic::render
