# sim: the pilot-in-the-loop engine (issue 5): delay lines, plant with
# deadband/limits/noise, turbulence and gusts, pilot models, tracking tasks,
# metrics, multi-rate engine, Monte Carlo runner, experiment files.
# Compensators come from compensate (the same objects the station runs);
# without that module the engine still builds and flies uncompensated.
set(sim_sources random.cc delay_line.cc link_conditions.cc turbulence.cc plant.cc pilot.cc ocm_pilot.cc forcing.cc task.cc metrics.cc engine.cc
    monte_carlo.cc experiment.cc reproduce.cc link_study.cc)
set(sim_deps reckon_lti reckon_airframe reckon_common Boost::headers Threads::Threads tomlplusplus::tomlplusplus)
if(TARGET reckon_compensate)
  list(APPEND sim_sources compensator.cc)
  list(APPEND sim_deps reckon_compensate)
else()
  list(APPEND sim_sources compensator_none.cc)
endif()
reckon_module(sim SOURCES ${sim_sources} DEPS ${sim_deps})
add_subdirectory(test)
