# dataset: voxelisation of strands into orientation volumes, training poses, sample files and
# (with the vision layers) training pairs (DESIGN.md §3, §6).
#
# The reading side (samples.cc: manifests, sample files), the voxeliser and the hairstyle sets
# (hairstyle_set.cc: hairgen + render previews) need no OpenCV, so the training-only build
# (HAIRGAN_WITH_VISION=OFF) keeps them; making pairs needs the orientation code (orient uses
# OpenCV), so pairs.cc and dataset_builder.cc are built only when the orient layer is.
# orient_recipe.cc uses only the fields of orient's OrientOptions struct (a header without OpenCV),
# so it builds without the orient library.
set(HAIRGAN_DATASET_SOURCES
  hairstyle_set.cc
  orient_recipe.cc
  samples.cc
  volume_preview.cc
  voxel_mask.cc
  voxelize.cc
  voxelize_bust.cc
  voxelize_files.cc
)
set(HAIRGAN_DATASET_LIBS hairgan_core hairgan_io hairgan_bust hairgan_hairgen hairgan_render)
if(TARGET hairgan_orient)
  list(APPEND HAIRGAN_DATASET_SOURCES pairs.cc dataset_builder.cc)
  list(APPEND HAIRGAN_DATASET_LIBS hairgan_orient)
endif()
add_library(hairgan_dataset ${HAIRGAN_DATASET_SOURCES})
target_include_directories(hairgan_dataset PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_dataset PUBLIC ${HAIRGAN_DATASET_LIBS} nlohmann_json::nlohmann_json)

set(HAIRGAN_DATASET_TESTS test_hair.cc voxel_mask_test.cc voxelize_test.cc voxelize_bust_test.cc
  pose_test.cc samples_test.cc hairstyle_set_test.cc orient_recipe_test.cc voxelize_files_test.cc)
if(TARGET hairgan_orient)
  list(APPEND HAIRGAN_DATASET_TESTS pairs_test.cc)
endif()
hairgan_add_test(hairgan_dataset_test SOURCES ${HAIRGAN_DATASET_TESTS} LIBS hairgan_dataset)
