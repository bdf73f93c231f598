# Benchmarks: one executable hairgan_<layer>_bench per file bench/<layer>_bench.cc, built when its
# layer is (bench/run.sh builds and runs them all; the binaries land in build/bench/). All but the
# net one use Google Benchmark (libbenchmark-dev); without it they are left out.
find_package(benchmark QUIET)

# hairgan_bench(LAYER [OWN_MAIN] [SOURCES extra...] [LIBS extra...]): hairgan_LAYER_bench from
# LAYER_bench.cc linked to hairgan_LAYER; OWN_MAIN = the file has its own main and timer.
function(hairgan_bench layer)
  cmake_parse_arguments(B "OWN_MAIN" "" "SOURCES;LIBS" ${ARGN})
  if(NOT TARGET hairgan_${layer})
    return()
  endif()
  if(NOT B_OWN_MAIN AND NOT benchmark_FOUND)
    message(STATUS "hairgan_${layer}_bench left out: Google Benchmark (libbenchmark-dev) not found")
    return()
  endif()
  add_executable(hairgan_${layer}_bench ${layer}_bench.cc ${B_SOURCES})
  target_link_libraries(hairgan_${layer}_bench PRIVATE hairgan_${layer} ${B_LIBS})
  if(NOT B_OWN_MAIN)
    target_link_libraries(hairgan_${layer}_bench PRIVATE benchmark::benchmark)
  endif()
endfunction()

hairgan_bench(io)
hairgan_bench(bust)
hairgan_bench(hairgen)
hairgan_bench(render)
hairgan_bench(orient)
hairgan_bench(dataset SOURCES ${HAIRGAN_SRC}/hairgan/dataset/test_hair.cc)
hairgan_bench(net OWN_MAIN)
hairgan_bench(synth)
