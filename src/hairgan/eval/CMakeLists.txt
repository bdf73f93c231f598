# eval: metrics (DESIGN.md §10). The volume and image metrics need only core, so the training layer (and the
# training-only build) can use them for validation.
add_library(hairgan_eval
  hair_defects.cc
  volume_metrics.cc
  image_metrics.cc
)
target_include_directories(hairgan_eval PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_eval PUBLIC hairgan_core)

hairgan_add_test(hairgan_eval_test
  SOURCES hair_defects_test.cc volume_metrics_test.cc image_metrics_test.cc
  LIBS hairgan_eval)
