# The generator of the shipped demo floor plan (office.pgm + office.yaml);
# tests/sim/world checks that the committed files are exactly its output.
add_executable(make_office_map make_office_map.cpp)
nbvscout_defaults(make_office_map)
