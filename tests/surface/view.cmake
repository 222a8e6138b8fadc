# `wavetank view` headless under Xvfb: it opens a window, renders frames,
# takes a scripted click and writes a screenshot showing a lit surface with a
# ripple. Skipped (VIEW_TEST_SKIPPED, ctest SKIP_REGULAR_EXPRESSION) when
# xvfb-run is missing or no GL context can be made. Fresh WORK each run: the
# screenshots are new files (the output rules never replace a foreign one).
find_program(XVFB xvfb-run)
if(NOT XVFB)
  message("VIEW_TEST_SKIPPED: no xvfb-run")
  return()
endif()
# Under the sanitizers (SANITIZE): Mesa's software GL driver (swrast_dri.so,
# dlopened by GLX) is unloaded before LeakSanitizer looks, so the blocks its
# globals still point to look leaked from an "<unknown module>". Preloading
# it keeps it mapped until the end: LSan then sees those blocks reachable,
# and nothing needs suppressing. The ASan runtime must otherwise come first
# in the library list, hence verify_asan_link_order=0.
if(SANITIZE)
  find_file(SWRAST swrast_dri.so PATHS /usr/lib/x86_64-linux-gnu/dri /usr/lib/dri /usr/lib64/dri NO_DEFAULT_PATH)
  if(SWRAST)
    set(ENV{LD_PRELOAD} "${SWRAST}")
    set(ENV{ASAN_OPTIONS} "$ENV{ASAN_OPTIONS}:verify_asan_link_order=0")
  endif()
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(args view ${SRC}/tests/surface/flat_view.toml --width 640 --height 480 --frames 25)
execute_process(COMMAND ${XVFB} -a -s "-screen 0 1024x768x24" ${CLI} ${args} --no-overlay --screenshot ${WORK}/still.png
                RESULT_VARIABLE rc1)
if(rc1 EQUAL 4)
  message("VIEW_TEST_SKIPPED: no OpenGL context under Xvfb")
  return()
endif()
execute_process(COMMAND ${XVFB} -a -s "-screen 0 1024x768x24" ${CLI} ${args} --click 320,260 --screenshot ${WORK}/click.png
                RESULT_VARIABLE rc2)
if(NOT rc1 EQUAL 0 OR NOT rc2 EQUAL 0)
  message(FATAL_ERROR "viewer failed: ${rc1} ${rc2}")
endif()
execute_process(COMMAND ${CHECK} ${WORK}/still.png ${WORK}/click.png 320 260 RESULT_VARIABLE rc3)
if(NOT rc3 EQUAL 0)
  message(FATAL_ERROR "screenshots do not show a lit surface with a ripple")
endif()
