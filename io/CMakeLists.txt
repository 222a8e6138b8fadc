# wavetank::io: scene reading (one key table), the result format (series,
# snapshots, .npy, meta.json with provenance) and its writer. Depends on
# the models only for the scene and state types. output_dir.hpp: where
# wavetank may write and how (the path rules, the target lock, partial
# directories and the atomic commit that never deletes or replaces anything
# wavetank did not write); every writer goes through it. Its four files
# (output_rules, output_lock, output_partials, output_dir) share
# output_dir_detail.hpp.
add_library(wavetank_io output_dir.cpp output_rules.cpp output_lock.cpp output_partials.cpp pgm.cpp scene_io.cpp scene_overrides.cpp scene_validate.cpp scene_keys.cpp toml_guard.cpp result.cpp result_writer.cpp
  result_reader.cpp npy.cpp provenance.cpp interrupt.cpp progress.cpp output_budget.cpp
  ${WAVETANK_BUILD_INFO_CPP})
add_dependencies(wavetank_io wavetank_build_info)
set_source_files_properties(${WAVETANK_BUILD_INFO_CPP} PROPERTIES GENERATED TRUE)
add_library(wavetank::io ALIAS wavetank_io)
# build_info.cpp is compiled in; its header io/build_info.hpp is installed with the others
wavetank_install_library(wavetank_io io HEADERS io)
target_link_libraries(wavetank_io
  PUBLIC wavetank::models wavetank::integrators nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus)
# wavetank::xdmf: a result's surface as XDMF 3 + HDF5 for ParaView (xdmf.hpp);
# its own library so that only the exporter links HDF5.
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(wavetank_xdmf xdmf.cpp)
add_library(wavetank::xdmf ALIAS wavetank_xdmf)
target_link_libraries(wavetank_xdmf PUBLIC wavetank_flags PRIVATE HDF5::HDF5)
