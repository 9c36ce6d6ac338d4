# sim: the gait and sensor simulator (docs/simulator.md).
stepfis_add_library(stepfis_sim SOURCES
  random.cpp
  course.cpp
  gait_plan.cpp
  motion.cpp
  walker.cpp
  sensor_model.cpp
  calibration_motion.cpp
  simulate.cpp
  population.cpp
  PUBLIC stepfis_io stepfis_signal
)
