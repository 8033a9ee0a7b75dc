# SPDX-License-Identifier: MIT
# Debian bookworm's libmujoco-dev (2.2.2) exports mujoco::mujoco with the
# include directory /usr/include/libqhull_r/ of libqhull-dev, which it does
# not depend on; CMake then refuses every target that links mujoco::mujoco
# ("includes non-existent path"). MuJoCo's public headers do not include
# qhull, so the directories that do not exist are dropped.
if(TARGET mujoco::mujoco)
  get_target_property(_pathctl_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  if(_pathctl_mj_inc)
    set(_pathctl_mj_keep "")
    foreach(_d IN LISTS _pathctl_mj_inc)
      if(EXISTS "${_d}")
        list(APPEND _pathctl_mj_keep "${_d}")
      endif()
    endforeach()
    set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_pathctl_mj_keep}")
  endif()
endif()
