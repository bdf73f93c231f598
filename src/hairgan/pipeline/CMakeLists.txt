# pipeline: photo → strands, `hairgan reconstruct` (DESIGN.md §1, paper §6).
add_library(hairgan_pipeline
  evaluate_reconstruction.cc
  model_lookup.cc
  reconstruct.cc
  reconstruction_output.cc
)
target_include_directories(hairgan_pipeline PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_pipeline PUBLIC hairgan_photo hairgan_net hairgan_synth hairgan_eval hairgan_dataset
                                              hairgan_render hairgan_viewer hairgan_io)

hairgan_add_test(hairgan_pipeline_test
  SOURCES defects_test.cc evaluate_reconstruction_test.cc reconstruct_test.cc
  LIBS hairgan_pipeline hairgan_train hairgan_dataset hairgan_hairgen)
if(TARGET hairgan_pipeline_test)
  target_compile_definitions(hairgan_pipeline_test PRIVATE
    HAIRGAN_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples")
endif()
