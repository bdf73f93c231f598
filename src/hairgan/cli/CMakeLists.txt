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

set(HAIRGAN_CLI_SOURCES main.cc version_command.cc)
set(HAIRGAN_CLI_LIBS hairgan_core CLI11::CLI11)
list(APPEND HAIRGAN_CLI_SOURCES render_command.cc)  # render
list(APPEND HAIRGAN_CLI_LIBS hairgan_render hairgan_io)  # render
list(APPEND HAIRGAN_CLI_SOURCES hairstyles_command.cc)  # hairgen
list(APPEND HAIRGAN_CLI_LIBS hairgan_hairgen hairgan_render hairgan_io)  # hairgen

add_executable(hairgan ${HAIRGAN_CLI_SOURCES})
target_include_directories(hairgan PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(hairgan PRIVATE ${HAIRGAN_CLI_LIBS})
# The binary sits at the top of the build folder: build/hairgan.
set_target_properties(hairgan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
