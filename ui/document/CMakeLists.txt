# The bottom layer: what is open (the model with its undo stack, the subject
# with its processed recordings), tuning runs on a worker, autosave. No widgets.
stepfis_ui_library(stepfis_ui_document
  model_document.cpp
  subject_session.cpp
  recording_entry.cpp
  tuning_run.cpp
  autosave.cpp
)
target_link_libraries(stepfis_ui_document PUBLIC stepfis_fis stepfis_io stepfis_signal stepfis_subject stepfis_tuning Qt6::Gui)
