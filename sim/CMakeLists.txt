add_library(talon_sim INTERFACE)
