riprap_add_test(test_fluid fluid
  SOURCES test_pressure.cpp test_verification.cpp test_channel.cpp test_open_channel.cpp
          test_guards.cpp test_solver_state.cpp
  LIBS riprap_fluid)
