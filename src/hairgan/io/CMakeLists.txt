add_library(hairgan_io
  cyhair.cc
  hair_stats.cc
  png.cc
  strand_export.cc
  strand_io.cc
  usc_data.cc
)
target_include_directories(hairgan_io PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_io PUBLIC hairgan_core PRIVATE PNG::PNG)

hairgan_add_test(hairgan_io_test
  SOURCES png_test.cc strand_io_test.cc strand_fuzz_test.cc
  LIBS hairgan_io)

if(HAIRGAN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(hairgan_io_bench ${CMAKE_SOURCE_DIR}/bench/io_bench.cc)
  target_link_libraries(hairgan_io_bench PRIVATE hairgan_io benchmark::benchmark)
endif()
