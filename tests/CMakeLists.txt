find_package(GTest REQUIRED)
include(GoogleTest)

# pcl_kinematics_add_test(<name> SOURCES ... LIBS ...): one GoogleTest program per module.
function(pcl_kinematics_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(test_${name} ${ARG_SOURCES})
  target_link_libraries(test_${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest_main)
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(test_${name} PRIVATE
    PCL_KINEMATICS_DATA_DIR="${PCL_KINEMATICS_DATA_DIR}"
    PCL_KINEMATICS_APPS_DIR="${CMAKE_BINARY_DIR}/apps")
  pcl_kinematics_set_warnings(test_${name})
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
endfunction()

# One folder per module (tests/<module>/), plus end-to-end suites, each with its CMakeLists.txt.
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
