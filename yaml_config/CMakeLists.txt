# yaml_config/: the one configuration composer (`file:` plus overrides, with
# the file each value came from), the typed field table every loader reads
# and prints with, and the helpers every YAML loader shares. Start-up only
# (yaml-cpp); at the bottom of the layer order, so the onboard and offboard
# loaders use it.
nbvscout_library(nbvscout_yaml_config SOURCES compose.cpp field_table.cpp DEPS nbvscout::yaml-cpp)
