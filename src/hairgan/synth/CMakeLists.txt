# synth: rough shape, orientation field, strand growth, synthesis (DESIGN.md §1, paper §6.2).
if(NOT TARGET hairgan_bust)
  message(STATUS "synth: skipped until the bust layer (hairgan_bust) is present")
  return()
endif()
add_library(hairgan_synth
  rough_shape.cc
  orientation_field.cc
  growth.cc
  synthesize.cc
  deform.cc
)
target_include_directories(hairgan_synth PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_synth PUBLIC hairgan_core hairgan_bust)

set(HAIRGAN_SYNTH_TEST_SOURCES rough_shape_test.cc growth_test.cc synthesize_test.cc deform_test.cc)
set(HAIRGAN_SYNTH_TEST_LIBS hairgan_synth)
# The round trip on procedural hairstyles needs the hairgen and dataset layers (tests only).
if(TARGET hairgan_hairgen AND TARGET hairgan_dataset AND TARGET hairgan_bust)
  list(APPEND HAIRGAN_SYNTH_TEST_SOURCES roundtrip_test.cc)
  list(APPEND HAIRGAN_SYNTH_TEST_LIBS hairgan_hairgen hairgan_dataset)
endif()
hairgan_add_test(hairgan_synth_test
  SOURCES ${HAIRGAN_SYNTH_TEST_SOURCES}
  LIBS ${HAIRGAN_SYNTH_TEST_LIBS})

if(HAIRGAN_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(hairgan_synth_bench ${CMAKE_SOURCE_DIR}/bench/synth_bench.cc)
    target_link_libraries(hairgan_synth_bench PRIVATE hairgan_synth benchmark::benchmark)
  endif()
endif()
