if(HAIRGAN_WITH_TORCH)
  set(HAIRGAN_WITH_TORCH_BOOL true)
else()
  set(HAIRGAN_WITH_TORCH_BOOL false)
endif()
if(HAIRGAN_WITH_VISION)
  set(HAIRGAN_WITH_VISION_BOOL true)
else()
  set(HAIRGAN_WITH_VISION_BOOL false)
endif()
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/hairgan/cli/version.h @ONLY)

add_executable(hairgan main.cc version_command.cc)
target_include_directories(hairgan PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(hairgan PRIVATE hairgan_core CLI11::CLI11)
# The binary sits at the top of the build folder: build/hairgan.
set_target_properties(hairgan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# hairgan_command(NAME SOURCE LAYERS...): adds the command `SOURCE` when every layer it needs is
# built (a layer is absent in the training-only build, or while it has not landed), and defines
# HAIRGAN_COMMAND_<NAME>=1 so main.cc registers it.
function(hairgan_command name source)
  foreach(layer ${ARGN})
    if(NOT TARGET hairgan_${layer})
      return()
    endif()
  endforeach()
  target_sources(hairgan PRIVATE ${source})
  foreach(layer ${ARGN})
    target_link_libraries(hairgan PRIVATE hairgan_${layer})
  endforeach()
  target_compile_definitions(hairgan PRIVATE HAIRGAN_COMMAND_${name}=1)
endfunction()

hairgan_command(CONVERT convert_command.cc io)
hairgan_command(INFO info_command.cc io)
hairgan_command(RENDER render_command.cc render io)
hairgan_command(VIEW view_command.cc viewer bust io)
hairgan_command(ORIENT orient_command.cc orient io)
hairgan_command(MODEL_INFO model_info_command.cc net)
hairgan_command(TRAIN train_command.cc train)
hairgan_command(EVALUATE evaluate_command.cc train)
hairgan_command(BUST bust_command.cc bust io)
hairgan_command(VOXELIZE voxelize_command.cc dataset io)
hairgan_command(HAIRSTYLES hairstyles_command.cc dataset hairgen)
hairgan_command(SYNTHESIZE synthesize_command.cc synth)
hairgan_command(DATASET dataset_command.cc dataset orient render io)
hairgan_command(PREDICT predict_command.cc net orient io)
hairgan_command(PHOTO photo_command.cc photo io)
hairgan_command(MATTE matte_command.cc photo net io)
hairgan_command(RECONSTRUCT reconstruct_command.cc pipeline)

# The error cases of `hairgan reconstruct` (exit status, message, nothing left behind).
if(TARGET hairgan_pipeline)
  add_test(NAME cli.ReconstructErrors
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/reconstruct_errors.sh $<TARGET_FILE:hairgan>
                   ${CMAKE_SOURCE_DIR}/examples/astronaut.png)
  # Two development-set photos (a small face; a cap that must be warned about).
  add_test(NAME cli.ReconstructDevelopmentPhotos
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/reconstruct_devset.sh $<TARGET_FILE:hairgan>)
  set_tests_properties(cli.ReconstructDevelopmentPhotos PROPERTIES TIMEOUT 180)
endif()

# hairgan's output in Debian's Blender, headless (scripts/blender_import_hair.py, the default OBJ).
if(TARGET hairgan_hairgen AND TARGET hairgan_bust AND TARGET hairgan_render)
  add_test(NAME cli.BlenderImport
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/blender_import.sh $<TARGET_FILE:hairgan>
                   ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli.BlenderImport PROPERTIES TIMEOUT 120)
endif()

# The viewer page (hairgan view) in Debian's headless Chromium (tests/viewer_browser.sh): no
# console errors, the hair drawn where RenderStrands draws it (IoU >= 0.9); 1- and 30k-strand pages.
if(TARGET hairgan_viewer_check)
  add_test(NAME cli.ViewerInChromium
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/viewer_browser.sh silhouette
                   $<TARGET_FILE:hairgan> $<TARGET_FILE:hairgan_viewer_check>)
  add_test(NAME cli.ViewerLoadsInChromium
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/viewer_browser.sh load
                   $<TARGET_FILE:hairgan> $<TARGET_FILE:hairgan_viewer_check>)
  set_tests_properties(cli.ViewerInChromium cli.ViewerLoadsInChromium PROPERTIES TIMEOUT 180)
endif()
hairgan_command(EVALUATE_RECONSTRUCTION evaluate_reconstruction_command.cc pipeline)
hairgan_command(EVALUATE_MASKS evaluate_masks_command.cc photo)
