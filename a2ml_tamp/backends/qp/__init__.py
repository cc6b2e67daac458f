"""The QP segment solver of eq. 7: the solver, its kinematics, the integration of its
steps, the weight schedule, the result and the QP kernels behind qpsolvers."""
