# viewer: the self-contained interactive 3D page (WebGL2) of a hair model (docs/viewer.md).
# Needs core and bust only (no OpenCV, no libtorch), so every build has it. The page template
# viewer_page.html is compiled in as bytes (embed_file.cmake), so nothing is read at run time.
set(HAIRGAN_VIEWER_PAGE_CC ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_page_template.cc)
add_custom_command(
  OUTPUT ${HAIRGAN_VIEWER_PAGE_CC}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/viewer_page.html
          -DOUTPUT=${HAIRGAN_VIEWER_PAGE_CC} -DSYMBOL=kViewerPageTemplate
          -DHEADER=hairgan/viewer/viewer_page_template.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer_page.html ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
  COMMENT "Embedding viewer_page.html"
  VERBATIM)
add_library(hairgan_viewer viewer.cc viewer_geometry.cc ${HAIRGAN_VIEWER_PAGE_CC})
target_include_directories(hairgan_viewer PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_viewer PUBLIC hairgan_core hairgan_bust PRIVATE nlohmann_json::nlohmann_json)

hairgan_add_test(hairgan_viewer_test
  SOURCES viewer_test.cc
  LIBS hairgan_viewer hairgan_hairgen hairgan_io)

# The browser test's driver (tests/viewer_browser.sh): headless Chromium over the DevTools
# protocol, silhouette IoU of a page against RenderStrands' mask, test hairstyles.
if(HAIRGAN_BUILD_TESTS)
  add_executable(hairgan_viewer_check viewer_check.cc headless_browser.cc)
  target_link_libraries(hairgan_viewer_check PRIVATE hairgan_viewer hairgan_render hairgan_io
                                                     hairgan_hairgen nlohmann_json::nlohmann_json)
endif()
