# Physics layer tests: drag dynamics, string barriers, contacts, determinism.
stringnet_add_test(test_physics
  SOURCES test_dynamics.cpp test_barrier.cpp test_barrier_side.cpp test_contacts.cpp test_determinism.cpp
    test_forces.cpp test_barrier_registry.cpp
  LIBS stringnet::physics
  LABELS physics)
