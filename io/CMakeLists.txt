# wavetank::io: where wavetank may write and how (output_dir.hpp): the path
# rules, the target lock, partial directories and the atomic commit that
# never deletes or replaces anything wavetank did not write. Every writer
# (ResultWriter, the experiments' Output, `mesh`) goes through it.
add_library(wavetank_io output_dir.cpp)
add_library(wavetank::io ALIAS wavetank_io)
target_link_libraries(wavetank_io PUBLIC wavetank_flags PRIVATE nlohmann_json::nlohmann_json)
