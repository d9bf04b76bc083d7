# offboard_link/ is the only code the onboard and offboard programs share.
add_library(nbvscout_link INTERFACE)
