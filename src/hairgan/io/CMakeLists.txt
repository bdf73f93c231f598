add_library(hairgan_io
  png.cc
)
target_include_directories(hairgan_io PUBLIC ${HAIRGAN_SRC})
target_link_libraries(hairgan_io PUBLIC hairgan_core PRIVATE PNG::PNG)

hairgan_add_test(hairgan_io_test
  SOURCES png_test.cc
  LIBS hairgan_io)
