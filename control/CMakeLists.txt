add_library(talon_control INTERFACE)
