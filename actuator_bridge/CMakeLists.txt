# Pure actuator model (Eigen/std only), shared by the model-in-the-loop runner and the servo emulator.
add_subdirectory(model)
