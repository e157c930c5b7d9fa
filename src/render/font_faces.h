#pragma once
// The faces of kFont that every drawing uses, regular and bold, loaded once per process.

#include <cairo.h>

namespace iglic::render {

/// kFont's face, regular or bold: owned here (not to be destroyed by the caller), the same
/// for the whole process until release_font_faces().
cairo_font_face_t* font_face(bool bold);

/// kFont's face as fontconfig finds it by name (Cairo's toy API), which font_face() falls
/// back to where the font files are not there; new, for the caller to destroy.
cairo_font_face_t* font_face_by_name(bool bold);

/// Lets go of the faces and of FreeType, for release_process_caches(): after it, Cairo
/// can reset its static data. A later font_face() loads them again.
void release_font_faces();
/// After Cairo has reset its static data, which lets go of the last font that used them:
/// FreeType itself.
void release_font_library();

}  // namespace iglic::render
