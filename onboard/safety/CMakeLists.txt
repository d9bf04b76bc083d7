# onboard/safety: the protective stop's field (pure geometry, no state).
nbvscout_library(nbvscout_safety SOURCES protective_field.cpp DEPS nbvscout_core nbvscout_base)
