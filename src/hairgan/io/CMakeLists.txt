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

# Optional libFuzzer target (clang only); see strand_libfuzzer.cc.
option(HAIRGAN_LIBFUZZER "Build the libFuzzer target for the strand readers (clang)" OFF)
if(HAIRGAN_LIBFUZZER AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # Coverage instrumentation of the readers themselves (this build tree only).
  target_compile_options(hairgan_io PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  add_executable(hairgan_strand_fuzzer strand_libfuzzer.cc)
  target_compile_options(hairgan_strand_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(hairgan_strand_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(hairgan_strand_fuzzer PRIVATE hairgan_io)
endif()
