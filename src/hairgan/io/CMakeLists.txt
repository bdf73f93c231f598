add_library(hairgan_io
  cyhair.cc
  hair_stats.cc
  maps_io.cc
  picture_size.cc
  png.cc
  strand_export.cc
  strand_io.cc
  usc_data.cc
  volume_npy.cc
)
target_include_directories(hairgan_io PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_io PUBLIC hairgan_core PRIVATE PNG::PNG)

hairgan_add_test(hairgan_io_test
  SOURCES maps_io_test.cc png_test.cc strand_io_test.cc strand_fuzz_test.cc volume_npy_test.cc
  LIBS hairgan_io)

# OpenVDB orientation volumes (.vdb), with the vision libraries only (the training-only build
# has no OpenVDB). Debian's libopenvdb-dev ships its FindOpenVDB module here; it needs
# Boost.Iostreams and TBB.
if(HAIRGAN_WITH_VISION)
  list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
  find_package(OpenVDB REQUIRED)
  target_sources(hairgan_io PRIVATE volume_vdb.cc)
  target_link_libraries(hairgan_io PRIVATE OpenVDB::openvdb)
  target_compile_definitions(hairgan_io PUBLIC HAIRGAN_HAS_VDB=1)
  if(TARGET hairgan_io_test)
    target_sources(hairgan_io_test PRIVATE volume_vdb_test.cc)
    target_link_libraries(hairgan_io_test PRIVATE OpenVDB::openvdb)
  endif()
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
