# `wavetank simulate` on the shallow-water dam break writes a complete result
# with ssp_rk3, and a split integrator is refused before any work (exit 2,
# naming time.integrator, nothing written).
include(${CMAKE_CURRENT_LIST_DIR}/cli_checks.cmake)
file(REMOVE_RECURSE "${WORK}")
set(SCENE "${SRC}/experiments/scenes/dam_break_dry.toml")
run_ok(simulate ${SCENE} --out "${WORK}/ok")
expect_files("${WORK}/ok" series.csv snapshots.csv heights.npy meta.json)
file(READ "${WORK}/ok/meta.json" meta)
string(JSON status GET "${meta}" run status)
string(JSON integ GET "${meta}" integrator name)
if(NOT status STREQUAL "completed" OR NOT integ STREQUAL "ssp_rk3")
  message(FATAL_ERROR "meta.json: status ${status}, integrator ${integ}")
endif()
expect_reject("symplectic_euler on shallow water" "time.integrator" simulate ${SCENE}
  --set time.integrator=symplectic_euler --out "${WORK}/split")
expect_nothing_written("symplectic_euler on shallow water" "${WORK}/split")
