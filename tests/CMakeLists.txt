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

# The installed package works for a project outside this tree (find_package + link + run).
add_test(NAME InstalledPackage.ConsumerBuildsAndRuns
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/consumer
          -DWORK_DIR=${CMAKE_BINARY_DIR}/consumer_check
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckConsumer.cmake)
set_tests_properties(InstalledPackage.ConsumerBuildsAndRuns PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
