# Cyclone DDS C types from idl/swarm.idl (idlc), generated into this folder's build dir so that
# its swarm.h never meets fastddsgen's.
idlc_generate(TARGET swarm_cyclone_idl FILES ${SWARM_IDL} NO_TYPE_INFO)
add_library(swarm_cyclone_types INTERFACE)
target_link_libraries(swarm_cyclone_types INTERFACE swarm_cyclone_idl)
