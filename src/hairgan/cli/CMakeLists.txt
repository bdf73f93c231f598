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
hairgan_command(ORIENT orient_command.cc orient io)
