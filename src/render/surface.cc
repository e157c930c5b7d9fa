#include "iglic/render/surface.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <png.h>

#include <bit>
#include <cassert>
#include <charconv>
#include <cmath>
#include <ctime>
#include <memory>

#include "cairo_handles.h"
#include "font_faces.h"
#include "canvas.h"

namespace iglic::render {
namespace {

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// "YYYY-MM-DDThh:mm:ssZ", the ISO 8601 form Cairo's PDF metadata takes.
std::string iso_date(std::int64_t seconds) {
  const std::time_t time = static_cast<std::time_t>(seconds);
  std::tm parts{};
  gmtime_r(&time, &parts);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &parts);
  return text;
}

void png_append(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data),
                                                         length);
}
void png_no_flush(png_structp) {}

// libpng reports errors by longjmp back here; this frame holds nothing that needs
// destroying.
bool write_png_rows(png_structp png, png_infop info, std::string& out, png_uint_32 width,
                    png_uint_32 height, png_bytepp row_pointers, bool bgrx_rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &out, png_append, png_no_flush);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // A figure is mostly flat colour: without row filters and at a low zlib level the file is
  // as small as Cairo's own PNG writer makes it, in a third of the time.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  if (bgrx_rows) {
    png_set_bgr(png);
    png_set_filler(png, 0, PNG_FILLER_AFTER);
  }
  png_write_image(png, row_pointers);
  png_write_end(png, info);
  return true;
}

// The image surface (CAIRO_FORMAT_RGB24) as a PNG file; empty on failure.
std::string encode_png(cairo_surface_t* surface) {
  const int width = cairo_image_surface_get_width(surface);
  const int height = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  // Each pixel is a native-endian 0x00RRGGBB word. On a little-endian machine its bytes
  // are B, G, R, unused, which libpng turns into RGB itself (png_set_bgr, png_set_filler),
  // so the rows go out straight from the surface; elsewhere they are copied to RGB first.
  std::vector<unsigned char> rgb;
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  constexpr bool kLittleEndian = std::endian::native == std::endian::little;
  if constexpr (kLittleEndian) {
    for (int row = 0; row < height; ++row) rows[static_cast<std::size_t>(row)] = data + row * stride;
  } else {
    const auto row_bytes = static_cast<std::size_t>(width) * 3;
    rgb.resize(row_bytes * static_cast<std::size_t>(height));
    for (int row = 0; row < height; ++row) {
      const auto* pixels = reinterpret_cast<const std::uint32_t*>(data + row * stride);
      unsigned char* target = rgb.data() + row_bytes * static_cast<std::size_t>(row);
      rows[static_cast<std::size_t>(row)] = target;
      for (int column = 0; column < width; ++column) {
        *target++ = static_cast<unsigned char>(pixels[column] >> 16);
        *target++ = static_cast<unsigned char>(pixels[column] >> 8);
        *target++ = static_cast<unsigned char>(pixels[column]);
      }
    }
  }
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return out;
  png_infop info = png_create_info_struct(png);
  const bool written = info != nullptr &&
                       write_png_rows(png, info, out, static_cast<png_uint_32>(width),
                                      static_cast<png_uint_32>(height), rows.data(),
                                      kLittleEndian);
  png_destroy_write_struct(&png, &info);
  if (!written) out.clear();
  return out;
}

PageLayout draw_on(cairo_surface_t* surface, double scale, const Painter& paint,
                   std::string& error) {
  const Context cairo(cairo_create(surface));
  cairo_scale(cairo.get(), scale, scale);
  Canvas canvas(cairo.get());
  const PageLayout layout = paint(canvas);
  if (cairo_status(cairo.get()) != CAIRO_STATUS_SUCCESS) {
    error = cairo_status_to_string(cairo_status(cairo.get()));
  }
  return layout;
}

// Cairo names an SVG page's group after the surface's number among every surface the
// process has made, so a page drawn after others in one process (by the Python module, say)
// would differ from the same page drawn first. The group is the page's only named surface;
// it is named as the first surface of a process is, as in the CLI's one drawing per run.
void name_page_group_as_first_surface(std::string& svg) {
  constexpr std::string_view kGroup = "<g id=\"surface";
  const std::size_t at = svg.find(kGroup);
  if (at == std::string::npos) return;
  const std::size_t digits = at + kGroup.size();
  std::size_t end = digits;
  while (end < svg.size() && svg[end] >= '0' && svg[end] <= '9') ++end;
  if (end == digits) return;
  svg[digits] = '1';
  svg.erase(digits + 1, end - digits - 1);
}

}  // namespace

int device_pixels(double size, double scale) {
  return static_cast<int>(std::lround(size * scale));
}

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

RenderResult render_page(const PageOptions& page, ImageFormat format, const std::string& title,
                         const Painter& paint) {
  assert(page.width >= kSmallestPage && page.width <= kLargestPage);
  assert(page.height >= kSmallestPage && page.height <= kLargestPage);
  assert(page.scale > 0 && page.scale <= 8);
  RenderResult result;
  // Each file gets a fresh surface, so that nothing drawn before shows in its bytes.
  Surface surface;
  double scale = 1.0;
  switch (format) {
    case ImageFormat::png:
      scale = page.scale;
      surface.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24,
                                               device_pixels(page.width, scale),
                                               device_pixels(page.height, scale)));
      break;
    case ImageFormat::svg:
      surface.reset(cairo_svg_surface_create_for_stream(append_bytes, &result.bytes, page.width,
                                                        page.height));
      break;
    case ImageFormat::pdf: {
      surface.reset(cairo_pdf_surface_create_for_stream(append_bytes, &result.bytes, page.width,
                                                        page.height));
      const std::string date = iso_date(page.document_time);
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, date.c_str());
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE, date.c_str());
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "iglic");
      if (!title.empty()) {
        cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, title.c_str());
      }
      break;
    }
  }
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    result.error = cairo_status_to_string(cairo_surface_status(surface.get()));
    return result;
  }
  result.layout = draw_on(surface.get(), scale, paint, result.error);
  if (!result.error.empty()) return result;
  if (format == ImageFormat::png) {
    cairo_surface_flush(surface.get());
    result.bytes = encode_png(surface.get());
    if (result.bytes.empty()) result.error = "the PNG encoder failed";
  }
  cairo_surface_finish(surface.get());
  if (result.error.empty() && cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    result.error = cairo_status_to_string(cairo_surface_status(surface.get()));
  }
  if (format == ImageFormat::svg) name_page_group_as_first_surface(result.bytes);
  return result;
}

RenderedImage render_page_image(const PageOptions& page, const Painter& paint) {
  RenderedImage image;
  image.width = device_pixels(page.width, page.scale);
  image.height = device_pixels(page.height, page.scale);
  const Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height));
  std::string error;
  image.layout = draw_on(surface.get(), page.scale, paint, error);
  cairo_surface_flush(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  image.rgb.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  for (int row = 0; row < image.height; ++row) {
    const auto* pixels = reinterpret_cast<const std::uint32_t*>(data + row * stride);
    for (int column = 0; column < image.width; ++column) {
      image.rgb[static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) +
                static_cast<std::size_t>(column)] = pixels[column] & 0xffffffU;
    }
  }
  return image;
}

void release_process_caches() {
  // Our faces first, then Cairo's caches, which hold the last references to them and
  // fontconfig patterns; then FreeType, and fontconfig's own configuration.
  release_font_faces();
  cairo_debug_reset_static_data();
  release_font_library();
  FcFini();
}

std::optional<std::int64_t> document_time_from_epoch(std::string_view text) {
  constexpr std::int64_t kEndOfYear9999 = 253402300799;
  std::int64_t seconds = 0;
  const char* end = text.data() + text.size();
  const auto [rest, error] = std::from_chars(text.data(), end, seconds);
  if (text.empty() || error != std::errc() || rest != end || seconds < 0 ||
      seconds > kEndOfYear9999) {
    return std::nullopt;
  }
  return seconds;
}

}  // namespace iglic::render
