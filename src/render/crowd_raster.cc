#include "crowd_raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "cairo_handles.h"
#include "canvas.h"
#include "style.h"

namespace iglic::render {
namespace {

// Positions of a dot within a pixel that are told apart, each way: at an eighth of a pixel
// the stamped dot lies within a sixteenth of where it was asked for.
constexpr int kSubpixelSteps = 8;

// A pixel mask: coverage 0..255, rows `stride` bytes apart.
struct Mask {
  unsigned char* data{};
  int width{};
  int height{};
  int stride{};
};

// One outcome's dot, rasterised by Cairo as a path would be filled on the page, at each of
// kSubpixelSteps squared positions within a pixel, and stamped from there.
class DotStamps {
 public:
  DotStamps(Shape shape, double size) {
    // Every shape of trace_marker lies within 1.2 sizes of its centre; a pixel more for its
    // antialiased edge.
    reach_ = static_cast<int>(std::ceil(1.2 * size)) + 1;
    tile_ = 2 * reach_ + 2;
    const int side = tile_ * kSubpixelSteps;
    atlas_.reset(cairo_image_surface_create(CAIRO_FORMAT_A8, side, side));
    const Context cairo(cairo_create(atlas_.get()));
    Canvas canvas(cairo.get());
    for (int qy = 0; qy < kSubpixelSteps; ++qy) {
      for (int qx = 0; qx < kSubpixelSteps; ++qx) {
        canvas.trace_marker(shape, qx * tile_ + reach_ + static_cast<double>(qx) / kSubpixelSteps,
                            qy * tile_ + reach_ + static_cast<double>(qy) / kSubpixelSteps, size);
      }
    }
    cairo_set_source_rgba(cairo.get(), 0, 0, 0, 1);
    cairo_fill(cairo.get());
    cairo_surface_flush(atlas_.get());
    data_ = cairo_image_surface_get_data(atlas_.get());
    stride_ = cairo_image_surface_get_stride(atlas_.get());
    // Each tile's covered pixels, so that a stamp touches no pixel it leaves as it is.
    for (int qy = 0; qy < kSubpixelSteps; ++qy) {
      for (int qx = 0; qx < kSubpixelSteps; ++qx) {
        Extent& extent = extents_[static_cast<std::size_t>(qy * kSubpixelSteps + qx)];
        extent = {tile_, tile_, 0, 0};
        const unsigned char* tile = data_ + qy * tile_ * stride_ + qx * tile_;
        for (int row = 0; row < tile_; ++row) {
          for (int column = 0; column < tile_; ++column) {
            if (tile[row * stride_ + column] == 0) continue;
            extent.first_column = std::min(extent.first_column, column);
            extent.first_row = std::min(extent.first_row, row);
            extent.end_column = std::max(extent.end_column, column + 1);
            extent.end_row = std::max(extent.end_row, row + 1);
          }
        }
      }
    }
  }

  // Stamps the dot centred at (x, y), pixel (0, 0) spanning [0, 1) each way, into `mask`.
  void stamp(const Mask& mask, double x, double y) const {
    int left = static_cast<int>(std::floor(x));
    int top = static_cast<int>(std::floor(y));
    int qx = static_cast<int>(std::lround((x - left) * kSubpixelSteps));
    int qy = static_cast<int>(std::lround((y - top) * kSubpixelSteps));
    if (qx == kSubpixelSteps) {
      qx = 0;
      ++left;
    }
    if (qy == kSubpixelSteps) {
      qy = 0;
      ++top;
    }
    left -= reach_;
    top -= reach_;
    const Extent& extent = extents_[static_cast<std::size_t>(qy * kSubpixelSteps + qx)];
    const int first_column = std::max(extent.first_column, -left);
    const int last_column = std::min(extent.end_column, mask.width - left);
    const int first_row = std::max(extent.first_row, -top);
    const int last_row = std::min(extent.end_row, mask.height - top);
    const unsigned char* tile = data_ + qy * tile_ * stride_ + qx * tile_;
    for (int row = first_row; row < last_row; ++row) {
      const unsigned char* from = tile + row * stride_;
      unsigned char* to = mask.data + (top + row) * mask.stride + left;
      for (int column = first_column; column < last_column; ++column) {
        // The union of two coverages a pixel's area would have if they lay independently
        // across it: for a dense crowd, whose dots overlap at random, about what the one
        // path's fill gives, where the larger of the two would leave gaps between dots.
        const unsigned a = to[column];
        const unsigned b = from[column];
        to[column] = static_cast<unsigned char>(a + b - (a * b + 127) / 255);
      }
    }
  }

 private:
  struct Extent {
    int first_column{};
    int first_row{};
    int end_column{};
    int end_row{};
  };
  Surface atlas_;
  std::array<Extent, kSubpixelSteps * kSubpixelSteps> extents_{};
  const unsigned char* data_{};
  int stride_{};
  int reach_{};
  int tile_{};
};

}  // namespace

void paint_crowd(cairo_t* cairo, const figure::CrowdGrid& grid, const PageLayout& layout,
                 double dot_size) {
  cairo_matrix_t to_device;
  cairo_get_matrix(cairo, &to_device);
  const bool on_pixels =
      cairo_surface_get_type(cairo_get_target(cairo)) == CAIRO_SURFACE_TYPE_IMAGE;
  const Box& frame = layout.frame;
  const Box device{to_device.xx * frame.x0 + to_device.x0, to_device.yy * frame.y0 + to_device.y0,
                   to_device.xx * frame.x1 + to_device.x0, to_device.yy * frame.y1 + to_device.y0};
  // Raster pixels per device unit: the image surface's own pixels, or a fixed resolution
  // for a vector page, coarser on a large page.
  double per_unit = on_pixels ? 1.0 : kCrowdRasterPixelsPerPoint;
  const double longest = std::max(device.x1 - device.x0, device.y1 - device.y0) * per_unit;
  if (!on_pixels && longest > kLargestCrowdRaster) per_unit *= kLargestCrowdRaster / longest;
  const int left = static_cast<int>(std::floor(device.x0 * per_unit));
  const int top = static_cast<int>(std::floor(device.y0 * per_unit));
  const int width = static_cast<int>(std::ceil(device.x1 * per_unit)) - left;
  const int height = static_cast<int>(std::ceil(device.y1 * per_unit)) - top;
  if (width <= 0 || height <= 0) return;

  // Where each column's and each row's dots go in the raster.
  const std::size_t cells = grid.cells();
  std::vector<double> column_x(cells);
  std::vector<double> row_y(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    const ChartPoint centre = grid.centre(i, i);
    column_x[i] = (to_device.xx * layout.x_of(centre.psi2) + to_device.x0) * per_unit - left;
    row_y[i] = (to_device.yy * layout.y_of(centre.psi1) + to_device.y0) * per_unit - top;
  }

  const Surface mask_surface(cairo_image_surface_create(CAIRO_FORMAT_A8, width, height));
  Surface layer;
  Context layer_cairo;
  if (!on_pixels) {
    layer.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
    layer_cairo.reset(cairo_create(layer.get()));
  }
  const Mask mask{cairo_image_surface_get_data(mask_surface.get()), width, height,
                  cairo_image_surface_get_stride(mask_surface.get())};
  if (mask.data == nullptr) return;  // Cairo could not make the surface: no memory
  const double dot_pixels = dot_size * to_device.xx * per_unit;
  for (const Outcome outcome : kLegendOrder) {
    const auto bit = static_cast<std::uint8_t>(1U << outcome_index(outcome));
    if ((grid.outcomes() & bit) == 0) continue;
    cairo_surface_flush(mask_surface.get());
    std::memset(mask.data, 0,
                static_cast<std::size_t>(mask.stride) * static_cast<std::size_t>(height));
    const DotStamps stamps(outcome_shape(outcome), dot_pixels);
    for (std::size_t row = 0; row < cells; ++row) {
      for (std::size_t column = 0; column < cells; ++column) {
        if ((grid.outcomes_in(column, row) & bit) != 0) {
          stamps.stamp(mask, column_x[column], row_y[row]);
        }
      }
    }
    cairo_surface_mark_dirty(mask_surface.get());
    const Rgb colour = outcome_colour(outcome);
    if (on_pixels) {
      cairo_save(cairo);
      cairo_identity_matrix(cairo);
      cairo_set_source_rgb(cairo, colour.red, colour.green, colour.blue);
      cairo_mask_surface(cairo, mask_surface.get(), left, top);
      cairo_restore(cairo);
    } else {
      cairo_set_source_rgb(layer_cairo.get(), colour.red, colour.green, colour.blue);
      cairo_mask_surface(layer_cairo.get(), mask_surface.get(), 0, 0);
    }
  }
  if (on_pixels) return;
  cairo_surface_flush(layer.get());
  cairo_save(cairo);
  cairo_identity_matrix(cairo);
  cairo_scale(cairo, 1.0 / per_unit, 1.0 / per_unit);
  cairo_set_source_surface(cairo, layer.get(), left, top);
  cairo_paint(cairo);
  cairo_restore(cairo);
}

}  // namespace iglic::render
