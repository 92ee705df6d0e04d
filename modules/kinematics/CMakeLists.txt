# Ceres (Debian libceres-dev) fits the paper's sum-of-norms rigid motion (eq. 9). Found here
# rather than at the top level so that only this module depends on it; it stays out of the
# public headers (PRIVATE), and the imported target is made global for static builds.
if(NOT TARGET Ceres::ceres)
  find_package(Ceres REQUIRED)
  if(TARGET Ceres::ceres)
    set_target_properties(Ceres::ceres PROPERTIES IMPORTED_GLOBAL TRUE)
  endif()
endif()

# Step III (Mukasa et al. 2014, section 6): annuli and cones, rigid motion fitting, merge-error
# clustering into kinematic cones (III.i) and cylinders (III.ii), the joint tree and fixed bone
# lengths (III.iii).
pcl_kinematics_add_module(kinematics
  SOURCES
    src/rigid_motion.cpp
    src/annulus_partition.cpp
    src/merge_error.cpp
    src/annulus_clustering.cpp
    src/kinematic_cone_estimator.cpp
    src/kinematic_cylinders.cpp
    src/rigid_area_split.cpp
    src/joint_area_split.cpp
    src/area_adjacency.cpp
    src/kinematic_estimator.cpp
    src/joint_pivot.cpp
    src/bone_length_optimizer.cpp
    src/joint_tree.cpp
    src/joint_carry.cpp
    src/surface_rigid_fit.cpp
  PUBLIC_DEPS pcl_kinematics::geodesic pcl_kinematics::alignment
  PRIVATE_DEPS Ceres::ceres)
