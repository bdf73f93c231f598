# dataset: voxelisation of strands into orientation volumes, training poses (DESIGN.md §3, §6).
set(HAIRGAN_DATASET_SOURCES
  pose.cc
  volume_preview.cc
  voxel_mask.cc
  voxelize.cc
)
set(HAIRGAN_DATASET_LIBS hairgan_core)
# The bust-dependent functions (BustMask, VoxelizeStrands, PoseBust) need the bust layer.
if(TARGET hairgan_bust)
  list(APPEND HAIRGAN_DATASET_SOURCES pose_bust.cc voxelize_bust.cc)
  list(APPEND HAIRGAN_DATASET_LIBS hairgan_bust)
endif()
add_library(hairgan_dataset ${HAIRGAN_DATASET_SOURCES})
target_include_directories(hairgan_dataset PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_dataset PUBLIC ${HAIRGAN_DATASET_LIBS})

set(HAIRGAN_DATASET_TESTS test_hair.cc voxel_mask_test.cc voxelize_test.cc pose_test.cc)
if(TARGET hairgan_bust)
  list(APPEND HAIRGAN_DATASET_TESTS voxelize_bust_test.cc)
endif()
hairgan_add_test(hairgan_dataset_test SOURCES ${HAIRGAN_DATASET_TESTS} LIBS hairgan_dataset)

if(HAIRGAN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(hairgan_dataset_bench ${CMAKE_SOURCE_DIR}/bench/dataset_bench.cc test_hair.cc)
  target_link_libraries(hairgan_dataset_bench PRIVATE hairgan_dataset benchmark::benchmark)
endif()
