pcl_kinematics_add_module(common
  SOURCES
    src/exceptions.cpp
    src/mesh_topology.cpp
    src/triangle_mesh.cpp
    src/mesh_sequence.cpp
    src/skeleton.cpp
    src/surface_denoiser.cpp
    src/rotation_fit.cpp
  PUBLIC_DEPS Eigen3::Eigen)
