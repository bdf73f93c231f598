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

hairgan_add_test(hairgan_dataset_test
  SOURCES test_hair.cc voxel_mask_test.cc voxelize_test.cc pose_test.cc
  LIBS hairgan_dataset)
