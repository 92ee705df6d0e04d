# SceneRenderer and kinematic_view. Rendering tests need an OpenGL context (with Debian's VTK an
# X server, e.g. xvfb-run ctest); without one they skip and say why.
find_package(VTK REQUIRED COMPONENTS IOImage)
pcl_kinematics_add_test(visualization SOURCES test_scene_renderer.cpp test_kinematic_view.cpp
  LIBS pcl_kinematics::visualization pcl_kinematics::io VTK::IOImage VTK::CommonDataModel)
# The end-to-end test runs the program; build it first when the apps are built.
if(TARGET kinematic_view)
  add_dependencies(test_visualization kinematic_view)
endif()
