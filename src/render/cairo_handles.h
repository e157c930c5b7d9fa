#pragma once
// Cairo surfaces and contexts owned as unique_ptrs, destroyed with Cairo's own functions.

#include <cairo.h>

#include <memory>

namespace iglic::render {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
struct ContextDeleter {
  void operator()(cairo_t* cairo) const { cairo_destroy(cairo); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

}  // namespace iglic::render
