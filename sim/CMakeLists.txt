# salsa_sim: MuJoCo world, EGL context, stereo camera, laser, drive, odometry,
# ground truth. Includes core/geometry/ and core/options_message.h (header-only)
# and nothing else of core/.

# Debian's libmujoco-dev 2.2.2 CMake config lists /usr/include/libqhull_r/,
# which the package does not install; CMake refuses a target with a missing
# include directory. Keep only the directories that exist.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
if(_mujoco_includes)
  set(_existing "")
  foreach(_dir ${_mujoco_includes})
    if(EXISTS "${_dir}" OR _dir MATCHES "\\$<")
      list(APPEND _existing "${_dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_existing}")
endif()

salsa_module(salsa_sim sim salsa_core_geometry mujoco::mujoco OpenGL::EGL ${OpenCV_LIBS} Eigen3::Eigen)

# salsa_sim_apartment: `salsa generate`'s procedural apartments (layout,
# furniture, images, loop path, visibility, MJCF). Pure of files apart from
# reading Debian's image packages.
salsa_module(salsa_sim_apartment sim/apartment salsa_sim salsa_recipe ${OpenCV_LIBS} fmt::fmt)
