# render: strand rasteriser, views, contact sheets (DESIGN.md §2 camera).
add_library(hairgan_render render.cc bust_raster.cc random_appearance.cc views.cc contact_sheet.cc)
target_include_directories(hairgan_render PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_render PUBLIC hairgan_core hairgan_bust)

hairgan_add_test(hairgan_render_test
  SOURCES render_test.cc render_bust_test.cc views_test.cc contact_sheet_test.cc
  LIBS hairgan_render hairgan_io)
