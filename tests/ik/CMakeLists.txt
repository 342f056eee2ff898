aura_test(ik_test
  SOURCES test_character.cc ik_jacobian_test.cc ik_solver_test.cc ik_no_alloc_test.cc
          pose_blend_test.cc ${AURA_SOURCE_ROOT}/tests/common/heap_counter.cc
  DEPS aura_ik)
