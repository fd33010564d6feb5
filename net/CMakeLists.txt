# lockstep::net: the decentralized team over an MQTT broker (libmosquitto): the wire format,
# the executor's remote team and the agent process. Depends on core only.
pkg_check_modules(MOSQUITTO REQUIRED IMPORTED_TARGET libmosquitto)

add_library(lockstep_net
  json.cpp
  wire.cpp
  protocol.cpp
  mqtt_client.cpp
  remote_team.cpp
  remote_team_late.cpp
  agent_host.cpp
)
add_library(lockstep::net ALIAS lockstep_net)
target_include_directories(lockstep_net PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(lockstep_net PUBLIC lockstep::core PRIVATE PkgConfig::MOSQUITTO
                      $<BUILD_INTERFACE:lockstep_warnings>)
