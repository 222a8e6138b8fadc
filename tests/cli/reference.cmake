# `wavetank reference` + `simulate` + `compare` end to end on the
# pre-tensioned periodic scene: the scheme-exact reference agrees with the
# nonlinear simulation to the nonlinearity's size (amplitude 0.01: measured
# rel_l2 ~ 5e-6; limit 1e-4), the exact lattice to the time-stepping error
# (measured ~4e-3; limit 2e-2); bad scenes and mismatched grids exit 2.
include(${CMAKE_CURRENT_LIST_DIR}/cli_checks.cmake)
file(REMOVE_RECURSE "${WORK}")
set(SCENE "${SRC}/experiments/scenes/pretensioned_periodic.toml")
run_ok(simulate ${SCENE} --out "${WORK}/sim" --quiet)
run_ok(reference ${SCENE} --kind scheme --out "${WORK}/scheme" --quiet)
run_ok(reference ${SCENE} --kind lattice --out "${WORK}/lattice" --quiet)
expect_files("${WORK}/scheme" series.csv snapshots.csv heights.npy meta.json)
file(READ "${WORK}/scheme/meta.json" meta)
string(JSON kind GET "${meta}" kind)
string(JSON which GET "${meta}" reference reference)
if(NOT kind STREQUAL "reference" OR NOT which STREQUAL "scheme")
  message(FATAL_ERROR "meta.json: kind ${kind}, reference ${which}")
endif()
function(check_rel ref limit)
  run_ok(compare "${WORK}/sim" "${WORK}/${ref}" --out "${WORK}/cmp_${ref}.csv")
  file(STRINGS "${WORK}/cmp_${ref}.csv" lines)
  list(REMOVE_AT lines 0)
  foreach(line IN LISTS lines)
    string(REPLACE "," ";" cols "${line}")
    list(GET cols 4 rel)
    if(rel GREATER ${limit})
      message(FATAL_ERROR "simulate vs ${ref}: rel_l2 ${rel} > ${limit} (${line})")
    endif()
  endforeach()
endfunction()
check_rel(scheme 1e-4)
check_rel(lattice 2e-2)
# refusals: exit 2, message names the key, nothing written
expect_reject(unstressed "model.s" reference ${SCENE} --set model.s=1.0 --out "${WORK}/bad")
expect_reject(force "disturbance[0].kind" reference ${SCENE} --set disturbance.0.kind=force --out "${WORK}/bad")
expect_nothing_written("a refused reference" "${WORK}/bad")
run_ok(reference ${SCENE} --set grid.nx=30 --kind lattice --out "${WORK}/small" --quiet)
expect_reject(grids "grids differ" compare "${WORK}/sim" "${WORK}/small")
run_ok(reference ${SCENE} --set record.snapshots=[0.0,5.0,10.0,15.0] --kind lattice --out "${WORK}/times" --quiet)
expect_reject(times "snapshot 3 is at t" compare "${WORK}/sim" "${WORK}/times")
# like with like (docs/theory.md s.6): a reference written at another damping
# than the run is refused, naming model.gamma, and writes no table
run_ok(reference ${SCENE} --set model.gamma=0.0 --kind lattice --out "${WORK}/undamped" --quiet)
expect_reject(damping "model.gamma" compare "${WORK}/sim" "${WORK}/undamped" --out "${WORK}/cmp_undamped.csv")
if(EXISTS "${WORK}/cmp_undamped.csv")
  message(FATAL_ERROR "a refused compare wrote its table")
endif()
# the water reference damps at the scene's rate gamma/m, as the lattice does
# (the mean and the closed forms: tests/reference/water_test.cpp), so the
# damped run compares with it
run_ok(reference ${SCENE} --kind water --out "${WORK}/water" --quiet)
run_ok(compare "${WORK}/sim" "${WORK}/water")
file(READ "${WORK}/water/meta.json" wmeta)
string(JSON wrate GET "${wmeta}" reference damping_rate)
string(JSON lrate GET "${meta}" reference damping_rate)
if(NOT wrate STREQUAL lrate OR wrate STREQUAL "0.0")
  message(FATAL_ERROR "water reference damping_rate ${wrate}, the scheme reference's ${lrate} (the scene's gamma/m)")
endif()
# the rate is the one the scene's model states (its registry row), whichever
# key sets it: iWave damps at model.alpha; its water reference takes that
# rate, the run compares with it, and a reference of another alpha is refused
# naming model.alpha (the per-model decay: tests/reference/model_damping_test.cpp)
set(BASIN "${SRC}/experiments/models/scenes/basin.toml")
set(WATER_UNITS --kind water --metres-per-h 0.25 --seconds-per-unit 1.0 --quiet)  # basin is in metres, seconds
run_ok(simulate ${BASIN} --set model.kind=iwave --set model.alpha=0.2 --set time.t_end=2.0 --out "${WORK}/iwave" --quiet)
run_ok(reference ${BASIN} --set model.kind=iwave --set model.alpha=0.2 --set time.t_end=2.0 ${WATER_UNITS}
       --out "${WORK}/iwave_water")
file(READ "${WORK}/iwave_water/meta.json" iwmeta)
string(JSON irate GET "${iwmeta}" reference damping_rate)
if(NOT irate EQUAL 0.2)
  message(FATAL_ERROR "the iWave scene's water reference damps at ${irate}, not its model.alpha 0.2")
endif()
run_ok(compare "${WORK}/iwave" "${WORK}/iwave_water")
run_ok(reference ${BASIN} --set model.kind=iwave --set model.alpha=0.1 --set time.t_end=2.0 ${WATER_UNITS}
       --out "${WORK}/iwave_water_other")
expect_reject(iwave_damping "model.alpha" compare "${WORK}/iwave" "${WORK}/iwave_water_other"
              --out "${WORK}/cmp_iwave_other.csv")
if(EXISTS "${WORK}/cmp_iwave_other.csv")
  message(FATAL_ERROR "a refused compare wrote its table")
endif()
