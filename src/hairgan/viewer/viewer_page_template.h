// The viewer page template (viewer_page.html in the source tree), compiled into the library by
// embed_file.cmake so the program needs no data file at run time. Placeholders, each exactly once:
// {{TITLE}} (HTML text), {{META}} (JSON), {{GEOMETRY}} (base64), {{PHOTO}} (an <img> or nothing).
#pragma once

#include <cstddef>

namespace hairgan {

extern const unsigned char kViewerPageTemplate[];  // the file's bytes (UTF-8), NUL-terminated
extern const size_t kViewerPageTemplateSize;       // without the NUL

}  // namespace hairgan
