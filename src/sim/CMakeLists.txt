# The gait and sensor simulator (docs/simulator.md).
target_sources(stepfis_core PRIVATE
  random.cpp
  course.cpp
  gait_plan.cpp
  motion.cpp
  walker.cpp
  sensor_model.cpp
  calibration_motion.cpp
  simulate.cpp
  population.cpp
)
