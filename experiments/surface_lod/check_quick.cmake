# ctest: surface_lod --quick writes every output, and its own invariant
# checks (no cracks, bound held at every dropped node, full detail at bound
# 0, triangle count non-increasing in the bound) pass (exit 0, meta flags).
# --force: the test rewrites its own result of the last run.
execute_process(COMMAND ${EXE} --quick --force --out ${WORK}/surface_lod --scene ${SRC}/experiments/scenes/paper_fig4.toml
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "surface_lod --quick failed: ${rc}")
endif()
foreach(f lod.csv render_cost.csv meta.json fig8_full_wireframe.png fig8_simplified_wireframe.png
          fig9_full_shaded.png fig9_simplified_shaded.png mesh_full.ply mesh_simplified.ply)
  if(NOT EXISTS ${WORK}/surface_lod/${f})
    message(FATAL_ERROR "missing ${f}")
  endif()
endforeach()
file(GLOB left ${WORK}/surface_lod.partial* ${WORK}/surface_lod.wavetank-lock)
if(left)
  message(FATAL_ERROR "partial directory or lock left behind: ${left}")
endif()
file(READ ${WORK}/surface_lod/meta.json meta)
string(JSON ok GET "${meta}" invariants_ok)
string(JSON mono GET "${meta}" count_monotone_in_tau)
string(JSON nfull GET "${meta}" figures triangles_full)
string(JSON nsimp GET "${meta}" figures triangles_simplified)
if(NOT ok OR NOT mono OR NOT nfull EQUAL 4802 OR NOT nsimp LESS nfull)
  message(FATAL_ERROR "invariants: ok=${ok} monotone=${mono} full=${nfull} simplified=${nsimp}")
endif()
file(READ ${WORK}/surface_lod/lod.csv csv)
string(REGEX MATCHALL "\n" lines "${csv}")
list(LENGTH lines n)
if(NOT n EQUAL 13)  # header + 3 distances x 4 bounds
  message(FATAL_ERROR "lod.csv has ${n} lines")
endif()
