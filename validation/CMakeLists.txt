# Quick versions of the validation checks (validation/<name>/check.py --quick), run by ctest -L validation.
# The full versions and the Markdown report: /usr/bin/python3 validation/run.py --leap build/leap
# The checks need /usr/bin/python3 with numpy, h5py and matplotlib.
set(LEAP_VALIDATION_QUICK poiseuille shear_wave lid_driven_cavity contact_angle rayleigh_taylor kh_stress layered_poiseuille
    laplace capillary_wave rigid_body sphere_drag ballistic sphere_entry anguilliform_swimmer dolphin_swim
    dolphin_geometry rigid_exit dolphin_jump)
foreach(name IN LISTS LEAP_VALIDATION_QUICK)
  add_test(NAME validation.${name}.quick
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${name}/check.py --quick
                   --leap $<TARGET_FILE:leap> --report ${CMAKE_BINARY_DIR}/validation/report-quick)
  # most quick checks take under a minute on 2 cores; the timeout leaves room for a loaded machine
  set_tests_properties(validation.${name}.quick PROPERTIES TIMEOUT 300 LABELS validation)
endforeach()
# Quick runs of one to two and a half minutes on the 2-core machine get twice the default: sphere_drag
# (Re 20, D = 8 cells in the 23 D x 8 D x 8 D quarter domain, about 146 s), laplace (the bubble at
# R = 20 cells), capillary_wave (lambda = 32 and 64 cells, two set-ups) and rigid_exit (the dolphin's
# exit and flight at dx = 0.1 m, about 110 s). Run time limits, not tolerances: the figures' limits
# are in each check.py.
set_tests_properties(validation.sphere_drag.quick validation.laplace.quick validation.capillary_wave.quick
                     validation.rigid_exit.quick PROPERTIES TIMEOUT 600)
