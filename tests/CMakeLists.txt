# Unit tests (GoogleTest) and output checks, run by ctest.
add_executable(leap_tests
  test_body_coupling.cpp
  test_boundary.cpp
  test_capillary_pressure.cpp
  test_case_file.cpp
  test_collision.cpp
  test_compare.cpp
  test_coupling.cpp
  test_descriptors.cpp
  test_interface_diagnostics.cpp
  test_kinematics.cpp
  test_les.cpp
  test_mesh.cpp
  test_midline.cpp
  test_rigid_body.cpp
  test_schedule.cpp
  test_wetting.cpp
  test_determinism.cpp
  test_dolphin.cpp
  test_swimmer.cpp
  test_swimmer_fluid.cpp
  test_stream_collide.cpp
  test_allen_cahn.cpp
  test_two_phase.cpp
  test_units.cpp)
# The sanitizer stage of ./make.sh test leaves out the test sources named here: the ones that
# instantiate the two-phase kernels themselves (test_two_phase, test_determinism, ...) took 14 of
# its 27 minutes of compiling. ctest runs them in the Release build; the kernels run under the
# sanitizers through the model instances that the other tests use.
set(LEAP_SANITIZE_SKIP_TESTS "" CACHE STRING "Test sources left out of a LEAP_SANITIZE build")
if(LEAP_SANITIZE)
  get_target_property(leap_test_sources leap_tests SOURCES)
  foreach(skipped IN LISTS LEAP_SANITIZE_SKIP_TESTS)
    if(NOT skipped IN_LIST leap_test_sources)
      message(FATAL_ERROR "LEAP_SANITIZE_SKIP_TESTS: ${skipped} is not a source of leap_tests")
    endif()
  endforeach()
  list(REMOVE_ITEM leap_test_sources ${LEAP_SANITIZE_SKIP_TESTS})
  set_property(TARGET leap_tests PROPERTY SOURCES ${leap_test_sources})
endif()
target_link_libraries(leap_tests PRIVATE leap_drivers GTest::gtest_main)
target_compile_definitions(leap_tests PRIVATE LEAP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
include(GoogleTest)
gtest_discover_tests(leap_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_test(NAME output.hdf5_xdmf_series_summary
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_output.py $<TARGET_FILE:leap>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_channel ${CMAKE_BINARY_DIR}/test-output/tiny_channel)
set_tests_properties(output.hdf5_xdmf_series_summary PROPERTIES LABELS output TIMEOUT 120)

find_program(PVPYTHON pvpython)
if(PVPYTHON)
  add_test(NAME output.paraview_opens_xdmf
    COMMAND ${PVPYTHON} --force-offscreen-rendering ${CMAKE_CURRENT_SOURCE_DIR}/check_paraview.py
            ${CMAKE_BINARY_DIR}/test-output/tiny_channel)
  set_tests_properties(output.paraview_opens_xdmf PROPERTIES LABELS output TIMEOUT 180
    DEPENDS output.hdf5_xdmf_series_summary)
else()
  message(WARNING "pvpython not found: the ParaView check of the XDMF output is not registered")
endif()

add_test(NAME output.memory_estimate_and_refusal
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_memory.py $<TARGET_FILE:leap>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/still_box ${CMAKE_BINARY_DIR}/test-output/memory)
set_tests_properties(output.memory_estimate_and_refusal PROPERTIES LABELS output TIMEOUT 180)

# Kill-and-restart (SIGKILL at a random moment after a checkpoint, SIGTERM), compared bitwise with
# the uninterrupted run: one fluid; water and air with LES and a shear flow, in double and float.
add_test(NAME output.restart_single_phase
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py $<TARGET_FILE:leap> ${CMAKE_BINARY_DIR}/test-output/restart
          single_phase ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_channel 1600 --set domain.dx=0.00025)
set(LEAP_RESTART_TWO_PHASE --set domain.dx=0.0016 --set "initial.air.velocity=[0.5,0.0,0.0]" --set "les.model=\"vreman\""
    --set output.fields_every=0.002)
add_test(NAME output.restart_two_phase
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py $<TARGET_FILE:leap> ${CMAKE_BINARY_DIR}/test-output/restart
          two_phase ${CMAKE_CURRENT_SOURCE_DIR}/data/still_box 300 ${LEAP_RESTART_TWO_PHASE})
add_test(NAME output.restart_two_phase_float
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py $<TARGET_FILE:leap> ${CMAKE_BINARY_DIR}/test-output/restart
          two_phase_float ${CMAKE_CURRENT_SOURCE_DIR}/data/still_box 300 ${LEAP_RESTART_TWO_PHASE}
          --set "lattice.precision=\"float\"")
# Water, air and a free body (the sphere entry, coarse): its state, the inside fluid, the event passed
# before the SIGTERM checkpoint (its action replayed), body.csv and events.csv.
add_test(NAME output.restart_two_phase_body
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py $<TARGET_FILE:leap> ${CMAKE_BINARY_DIR}/test-output/restart
          two_phase_body ${CMAKE_SOURCE_DIR}/validation/sphere_entry 200 --set domain.dx=0.003)
# A deforming swimmer whose schedule switches on an event before the checkpoint: the swimmer's
# rotation and the phases' start times.
add_test(NAME output.restart_swimmer
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py $<TARGET_FILE:leap> ${CMAKE_BINARY_DIR}/test-output/restart
          swimmer ${CMAKE_CURRENT_SOURCE_DIR}/data/swimmer_box 200)
set_tests_properties(output.restart_single_phase output.restart_two_phase output.restart_two_phase_float
                     output.restart_two_phase_body output.restart_swimmer PROPERTIES LABELS output TIMEOUT 300)

# A failed write (a full disk: a small tmpfs, skipped where it cannot be mounted; a directory that
# cannot be created) stops the run naming the file; the last good checkpoint stays and restarts.
add_test(NAME output.write_failure
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_write_failure.py $<TARGET_FILE:leap>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_channel ${CMAKE_BINARY_DIR}/test-output/write_failure)
set_tests_properties(output.write_failure PROPERTIES LABELS output TIMEOUT 120 SKIP_RETURN_CODE 77)

# Cases that leap check accepts do not blow up at the start; beyond the measured gravity bound they
# are refused with the bound and a time step that satisfies it (high-tau air: ratio 1000, tau 2.4).
add_test(NAME output.start_stability
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_start_stability.py $<TARGET_FILE:leap>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/rising_bubble ${CMAKE_BINARY_DIR}/test-output/start_stability)
set_tests_properties(output.start_stability PROPERTIES LABELS output TIMEOUT 300)

add_subdirectory(fuzz)
