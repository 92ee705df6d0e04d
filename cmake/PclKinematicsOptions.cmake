# Compiler settings shared by every target of the project.

if(PCL_KINEMATICS_USE_CCACHE)
  find_program(PCL_KINEMATICS_CCACHE ccache)
  if(PCL_KINEMATICS_CCACHE)
    set(CMAKE_C_COMPILER_LAUNCHER ${PCL_KINEMATICS_CCACHE})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${PCL_KINEMATICS_CCACHE})
  endif()
endif()

if(PCL_KINEMATICS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for the project's own code only (PCL and VTK headers are included as SYSTEM).
function(pcl_kinematics_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-deprecated-declarations)
endfunction()
