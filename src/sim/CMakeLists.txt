# sim: the pilot-in-the-loop engine (issue 5): delay lines, plant with
# deadband/limits/noise, turbulence and gusts, pilot models, tracking tasks,
# metrics, multi-rate engine, Monte Carlo runner, experiment files.
# Compensators come from compensate, the link's receiver, horizon tracker
# and delay profiles from link's socket-free core: the same objects the
# station runs.
reckon_module(sim
  SOURCES random.cc delay_line.cc link_conditions.cc turbulence.cc plant.cc pilot.cc ocm_pilot.cc forcing.cc task.cc
          identification_input.cc
          metrics.cc engine.cc monte_carlo.cc experiment.cc compensator.cc reproduce.cc link_study.cc
  DEPS reckon_lti reckon_airframe reckon_compensate reckon_link_core reckon_common Boost::headers Threads::Threads
       tomlplusplus::tomlplusplus)
add_subdirectory(test)
