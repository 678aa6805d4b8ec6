# Data-parallel training under mpirun (tests/mpi/mpi_training_test.sh): where ogmp is built with
# MPI; a case is skipped (exit 77) where mpirun is missing.
if(NOT OGMP_HAVE_MPI OR NOT TARGET ogmp_engine)
  return()
endif()
set(ogmp_mpirun "${MPIEXEC_EXECUTABLE}")
if(NOT ogmp_mpirun)
  set(ogmp_mpirun mpirun)
endif()
foreach(case reach_avoid_bitwise soccer_kick_bitwise soccer_kick_resume_two_ranks rank0_writes
        resume_in_one_rank rank_killed
        rank_hangs)
  add_test(NAME "mpi: ${case}"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_training_test.sh ${case} ${CMAKE_BINARY_DIR}/bin
            ${ogmp_mpirun})
  # The bound on a dead or silent rank: well above the cases' own time, far below a hang's.
  set_tests_properties("mpi: ${case}" PROPERTIES LABELS "integration;mpi" SKIP_RETURN_CODE 77
    TIMEOUT 300 RUN_SERIAL TRUE)
endforeach()
