pcl_kinematics_add_module(synthetic
  SOURCES
    src/primitives.cpp
    src/body_model.cpp
    src/body_presets.cpp
    src/body_pose.cpp
    src/body_field.cpp
    src/iso_surface.cpp
    src/clearance.cpp
    src/motion_generator.cpp
    src/skinning.cpp
    src/ground_truth.cpp
    src/articulated_body_generator.cpp
    src/surface_sampling.cpp
  PUBLIC_DEPS pcl_kinematics::common
  # VTK only inside src/iso_surface.cpp (flying edges); no VTK type in a public header.
  PRIVATE_DEPS VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore Threads::Threads)
