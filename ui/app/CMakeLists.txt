# The main window (its panels declared once in panel_table), the dialogs
# (MessageSink), the command line; and the executable.
stepfis_ui_library(stepfis_ui_app
  message_sink.cpp
  panel_table.cpp
  startup.cpp
  main_window.cpp
)
target_link_libraries(stepfis_ui_app
  PUBLIC stepfis_ui_views stepfis_ui_models stepfis_ui_document stepfis_fis stepfis_io Qt6::Widgets)

add_executable(stepfis-workbench main.cpp)
target_link_libraries(stepfis-workbench PRIVATE stepfis_ui_app stepfis_warnings)
