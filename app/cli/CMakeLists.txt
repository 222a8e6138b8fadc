# wavetank-cli: the program behind `./wavetank SUBCOMMAND`. CLI11 is slow to
# compile, so it lives in main.cpp alone; commands are in their own files.
add_library(wavetank_commands advise.cpp catalog.cpp simulate.cpp reference.cpp compare.cpp mesh.cpp
  sweep.cpp sweep_spec.cpp sweep_run.cpp sweep_merge.cpp result_surface.cpp export.cpp render.cpp)
target_link_libraries(wavetank_commands PUBLIC wavetank::run wavetank::reference wavetank::surface
  PRIVATE wavetank::xdmf wavetank::render)
# the sweep file is TOML like a scene (app/cli/sweep_spec.cpp)
target_link_libraries(wavetank_commands PRIVATE tomlplusplus::tomlplusplus)
add_executable(wavetank-cli main.cpp)
target_link_libraries(wavetank-cli PRIVATE wavetank_commands CLI11::CLI11)
target_link_libraries(wavetank-cli PRIVATE wavetank_view)
