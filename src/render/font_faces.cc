#include "font_faces.h"

#include <cairo-ft.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <mutex>

#include "style.h"

namespace iglic::render {
namespace {

// The faces come straight from the font files that the build found (IGLIC_FONT_FILE and
// IGLIC_BOLD_FONT_FILE, the files fontconfig gives for kFont on the build machine) through
// FreeType: so a chart does not start fontconfig, whose start-up, reading its
// configuration and its cache of every font the machine has, costs about as much as
// drawing the chart. Where the files are not there (a binary taken to another system, or
// a build that found none), a face is found by name through fontconfig, as Cairo's toy
// API finds it. The glyphs are the same either way: iglic sets every font option that
// matters (Canvas's constructor), and fontconfig's own settings for DejaVu Sans
// (hinting, subpixel filters) are all overridden by them.
#ifndef IGLIC_FONT_FILE
#define IGLIC_FONT_FILE ""
#endif
#ifndef IGLIC_BOLD_FONT_FILE
#define IGLIC_BOLD_FONT_FILE ""
#endif

struct Faces {
  std::mutex mutex;
  FT_Library library{nullptr};
  cairo_font_face_t* faces[2]{nullptr, nullptr};  // regular, bold
};

Faces& faces() {
  static Faces all;
  return all;
}

const cairo_user_data_key_t kFreeTypeFaceKey{};

// A face from `path` through FreeType, or null where it cannot be loaded.
cairo_font_face_t* face_from_file(FT_Library library, const char* path) {
  if (library == nullptr || path[0] == '\0') return nullptr;
  FT_Face face = nullptr;
  if (FT_New_Face(library, path, 0, &face) != 0) return nullptr;
  cairo_font_face_t* cairo_face = cairo_ft_font_face_create_for_ft_face(face, 0);
  // The FreeType face lives as long as Cairo's face, which Cairo's font caches share.
  const auto done = [](void* ft_face) { FT_Done_Face(static_cast<FT_Face>(ft_face)); };
  if (cairo_font_face_status(cairo_face) != CAIRO_STATUS_SUCCESS ||
      cairo_font_face_set_user_data(cairo_face, &kFreeTypeFaceKey, face, done) !=
          CAIRO_STATUS_SUCCESS) {
    cairo_font_face_destroy(cairo_face);
    FT_Done_Face(face);
    return nullptr;
  }
  return cairo_face;
}

}  // namespace

cairo_font_face_t* font_face(bool bold) {
  Faces& all = faces();
  const std::lock_guard lock(all.mutex);
  cairo_font_face_t*& face = all.faces[bold ? 1 : 0];
  if (face != nullptr) return face;
  if (all.library == nullptr && FT_Init_FreeType(&all.library) != 0) all.library = nullptr;
  face = face_from_file(all.library, bold ? IGLIC_BOLD_FONT_FILE : IGLIC_FONT_FILE);
  if (face == nullptr) face = font_face_by_name(bold);
  return face;
}

cairo_font_face_t* font_face_by_name(bool bold) {
  return cairo_toy_font_face_create(kFont, CAIRO_FONT_SLANT_NORMAL,
                                    bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
}

void release_font_faces() {
  Faces& all = faces();
  const std::lock_guard lock(all.mutex);
  for (cairo_font_face_t*& face : all.faces) {
    if (face != nullptr) cairo_font_face_destroy(face);
    face = nullptr;
  }
}

void release_font_library() {
  Faces& all = faces();
  const std::lock_guard lock(all.mutex);
  if (all.library != nullptr) FT_Done_FreeType(all.library);
  all.library = nullptr;
}

}  // namespace iglic::render
