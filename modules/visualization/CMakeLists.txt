# Rendering needs more of VTK than the top level finds (CommonCore CommonDataModel FiltersCore
# ImagingCore): the OpenGL2 backend, PNG output and the sphere source, found here so that only
# this module depends on them.
find_package(VTK REQUIRED COMPONENTS
  RenderingCore RenderingOpenGL2 FiltersSources IOImage)
# Debian's VTK 9.1 renders through X11 only (no EGL, no OSMesa): the X display is opened here,
# so that a missing X server becomes an exception instead of VTK's abort().
find_package(X11 REQUIRED)

pcl_kinematics_add_module(visualization
  SOURCES
    src/scene_renderer.cpp
  PUBLIC_DEPS pcl_kinematics::common
  # VTK and X11 only inside src/scene_renderer.cpp; no VTK type in a public header.
  PRIVATE_DEPS VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources
               VTK::RenderingCore VTK::RenderingOpenGL2 VTK::IOImage X11::X11)
