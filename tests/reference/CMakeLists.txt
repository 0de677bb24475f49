# Self-tests of the reference module: closed forms against the general
# solvers, energy balance, limits and finite-difference checks.
add_executable(reference_tests
  test_collision_closed_form.cpp
  test_two_body_collision.cpp
  test_modal_response.cpp
  test_lattice_elastic_constants.cpp
  test_prestrained_lattice.cpp
  test_lattice_modes.cpp
  test_hcp_lattice_moduli.cpp
  test_affine_stiffness.cpp
  test_isotropic_relations.cpp
)
# quadmath: the templates are also instantiated with boost float128.
target_link_libraries(reference_tests PRIVATE veridem_reference GTest::gtest_main quadmath)
veridem_precompile(reference_tests TESTS)
if(TARGET veridem_flags)  # the project's warning and -ffp-contract=off flags
  target_link_libraries(reference_tests PRIVATE veridem_flags)
endif()
gtest_discover_tests(reference_tests PROPERTIES LABELS default)
