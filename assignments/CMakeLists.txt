# The assignments, in the order of the course. Each names the files its students write (the stubs
# here, the instructors' versions under solutions/ with the same names) and its public tests;
# raylab_add_assignment (cmake/RaylabAssignment.cmake) builds both flavours and the tests.

raylab_add_assignment(a1-vectors
  UNITS vector.cpp point.cpp
  TESTS tests/vector_test.cpp tests/point_test.cpp)

raylab_add_assignment(a2-rays-planes
  UNITS ray.cpp plane.cpp
  TESTS tests/ray_test.cpp tests/plane_test.cpp)

raylab_add_assignment(a3-spheres
  UNITS sphere.cpp
  TESTS tests/sphere_test.cpp)
