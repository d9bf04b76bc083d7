# offboard_link/ is the only code the onboard and offboard programs share:
# the radio link's wire format and transport.
