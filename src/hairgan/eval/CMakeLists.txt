# eval: metrics (DESIGN.md §10). The volume and image metrics need only core, so the training layer (and the
# training-only build) can use them for validation. reference_mask reads the hand-drawn reference hair
# masks of the development set (tests/data/hair_masks).
add_library(hairgan_eval
  hair_defects.cc
  volume_metrics.cc
  image_metrics.cc
  reference_mask.cc
)
target_include_directories(hairgan_eval PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_eval PUBLIC hairgan_core PRIVATE nlohmann_json::nlohmann_json)

hairgan_add_test(hairgan_eval_test
  SOURCES hair_defects_test.cc volume_metrics_test.cc image_metrics_test.cc reference_mask_test.cc
  LIBS hairgan_eval)
if(TARGET hairgan_eval_test)
  target_compile_definitions(hairgan_eval_test PRIVATE
    HAIRGAN_HAIR_MASKS_DIR="${CMAKE_SOURCE_DIR}/tests/data/hair_masks")
endif()
