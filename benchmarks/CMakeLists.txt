# Google Benchmark kernels, one program per module, in <build>/benchmarks. Run them by hand:
# they measure speed, which no unit test asserts.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)

# pcl_kinematics_add_benchmark(<name> SOURCES ... LIBS ...)
function(pcl_kinematics_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(bench_${name} ${ARG_SOURCES})
  target_link_libraries(bench_${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  target_compile_definitions(bench_${name} PRIVATE
    PCL_KINEMATICS_DATA_DIR="${PCL_KINEMATICS_DATA_DIR}")
  pcl_kinematics_set_warnings(bench_${name})
endfunction()

file(GLOB bench_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS bench_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
