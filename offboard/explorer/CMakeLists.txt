# The offboard NBV process's exploration loop (ExplorationSession), the
# link-to-layout local model adapter and the session's journal records.
# Pure offboard code: it allocates freely and touches no file descriptor.
nbvscout_library(nbvscout_explorer
  SOURCES explorer_params.cpp link_model_adapter.cpp session_record.cpp model_record.cpp exploration_session.cpp
  DEPS nbvscout_layout nbvscout_posegraph nbvscout_nbv nbvscout_link nlohmann_json::nlohmann_json)
