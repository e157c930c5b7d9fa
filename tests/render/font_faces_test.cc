// The chart's font is loaded from its files through FreeType, without fontconfig, and
// draws exactly what the face fontconfig finds by name draws: the same pixels for every
// glyph iglic writes, in both weights and at every size the charts use.

#include "font_faces.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "canvas.h"

namespace iglic::render {
namespace {

// `text` drawn in `face` at `size` with the canvas's font options, as image bytes.
std::vector<unsigned char> drawn(cairo_font_face_t* face, double size, const std::string& text) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 900, 60);
  cairo_t* cairo = cairo_create(surface);
  const Canvas canvas(cairo);  // its font options: greyscale antialiasing, no hinting
  cairo_set_source_rgb(cairo, 0, 0, 0);
  cairo_set_font_face(cairo, face);
  cairo_set_font_size(cairo, size);
  cairo_move_to(cairo, 3.3, 40.6);
  cairo_show_text(cairo, text.c_str());
  cairo_surface_flush(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  std::vector<unsigned char> bytes(data, data + cairo_image_surface_get_stride(surface) * 60);
  cairo_destroy(cairo);
  cairo_surface_destroy(surface);
  return bytes;
}

class FontFaces : public ::testing::Test {
 protected:
  void TearDown() override { release_process_caches(); }
};

// Where the build found the font files, the faces are FreeType's, not fontconfig's.
TEST_F(FontFaces, AreLoadedFromTheFontFiles) {
  for (const bool bold : {false, true}) {
    cairo_font_face_t* face = font_face(bold);
    ASSERT_EQ(cairo_font_face_status(face), CAIRO_STATUS_SUCCESS);
    EXPECT_EQ(cairo_font_face_get_type(face), CAIRO_FONT_TYPE_FT) << (bold ? "bold" : "regular");
    EXPECT_EQ(font_face(bold), face);  // once per process
  }
}

// The glyphs are fontconfig's to the pixel: digits, signs, Greek letters, the degree sign.
TEST_F(FontFaces, DrawWhatFontconfigsFacesDraw) {
  const std::string text =
      "iglic -0.25 +1e-05 \xCF\x88\xE2\x82\x81 \xCF\x80/4 90\xC2\xB0 break3or4 (Wg) %,;:!?";
  for (const bool bold : {false, true}) {
    const std::unique_ptr<cairo_font_face_t, decltype(&cairo_font_face_destroy)> by_name(
        font_face_by_name(bold), cairo_font_face_destroy);
    const std::vector<unsigned char> some = drawn(by_name.get(), 12.0, text);
    EXPECT_GT(std::count_if(some.begin(), some.end(), [](unsigned char byte) { return byte != 0; }),
              1000);  // the text is drawn, not an empty image
    for (const double size : {7.5, 10.0, 12.0, 13.5, 16.0, 28.0}) {
      SCOPED_TRACE(std::string(bold ? "bold " : "regular ") + std::to_string(size));
      EXPECT_EQ(drawn(font_face(bold), size, text), drawn(by_name.get(), size, text));
    }
  }
}

}  // namespace
}  // namespace iglic::render
