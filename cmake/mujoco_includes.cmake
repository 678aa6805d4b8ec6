# Debian's libmujoco-dev export names /usr/include/libqhull_r/, which the package does not
# install (MuJoCo's public headers never include qhull), and CMake refuses a missing interface
# include directory. Imported targets are per directory, so each directory that calls
# find_package(mujoco) calls this after it.
function(ogmp_drop_missing_mujoco_includes)
  get_target_property(_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(_existing)
  foreach(_dir IN LISTS _includes)
    if(EXISTS "${_dir}")
      list(APPEND _existing "${_dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_existing}")
endfunction()
