# render: strand rasteriser, views, contact sheets (DESIGN.md §2 camera).
set(HAIRGAN_RENDER_SOURCES render.cc views.cc contact_sheet.cc)
set(HAIRGAN_RENDER_LIBS hairgan_core)
# The bust layer provides Bust::Mesh / Bust::Posed (render_bust.cc); without it (while the bust
# layer lands) the layer renders bare meshes only.
if(TARGET hairgan_bust)
  list(APPEND HAIRGAN_RENDER_SOURCES render_bust.cc)
  list(APPEND HAIRGAN_RENDER_LIBS hairgan_bust)
endif()
add_library(hairgan_render ${HAIRGAN_RENDER_SOURCES})
target_include_directories(hairgan_render PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_render PUBLIC ${HAIRGAN_RENDER_LIBS})

set(HAIRGAN_RENDER_TEST_SOURCES render_test.cc views_test.cc contact_sheet_test.cc)
hairgan_add_test(hairgan_render_test
  SOURCES ${HAIRGAN_RENDER_TEST_SOURCES}
  LIBS hairgan_render hairgan_io)

if(HAIRGAN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(hairgan_render_bench ${CMAKE_SOURCE_DIR}/bench/render_bench.cc)
  target_link_libraries(hairgan_render_bench PRIVATE hairgan_render benchmark::benchmark)
endif()
