# salsa_sim: MuJoCo world, EGL context, stereo camera, laser, drive, odometry,
# ground truth. Never includes core/.
salsa_module(salsa_sim sim mujoco::mujoco OpenGL::EGL ${OpenCV_LIBS} Eigen3::Eigen)
