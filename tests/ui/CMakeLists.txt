# QtTest GUI tests (label "gui"). They run on the offscreen platform, where the
# 3-D surface shows a placeholder (no OpenGL needed); the heat map, charts and
# tables are plain widgets and are tested for real.
find_package(Qt6 REQUIRED COMPONENTS Test)

# stepfis_add_qttest(name LIBS <ui libraries> SOURCES <files>)
function(stepfis_add_qttest name)
  cmake_parse_arguments(T "" "" "LIBS;SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} stepfis_warnings Qt6::Test)
  target_compile_definitions(${name} PRIVATE STEPFIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STEPFIS_SHARED_DIR="${STEPFIS_SHARED_DIR}")
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS gui TIMEOUT 120
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen;STEPFIS_NO_GL=1")
endfunction()

# The item models on a document, without any window.
stepfis_add_qttest(test_ui_models LIBS stepfis_ui_models SOURCES test_ui_models.cpp)
stepfis_add_qttest(test_workbench LIBS stepfis_ui_app SOURCES test_workbench.cpp)
stepfis_add_qttest(test_subject LIBS stepfis_ui_app SOURCES test_subject.cpp)
# A model's step-feature span: the session, the Validation panel, the tuning panel.
stepfis_add_qttest(test_feature_span LIBS stepfis_ui_app SOURCES test_feature_span.cpp)
# Steps on the model views, calibration residuals (compared with the stepfis CLI).
stepfis_add_qttest(test_model_steps LIBS stepfis_ui_app SOURCES test_model_steps.cpp)
target_compile_definitions(test_model_steps PRIVATE STEPFIS_CLI="$<TARGET_FILE:stepfis>")
add_dependencies(test_model_steps stepfis)
# The Compare and Trajectory tabs (the track's end compared with `stepfis pdr --json`).
stepfis_add_qttest(test_compare_trajectory LIBS stepfis_ui_app SOURCES test_compare_trajectory.cpp)
target_compile_definitions(test_compare_trajectory PRIVATE STEPFIS_CLI="$<TARGET_FILE:stepfis>")
add_dependencies(test_compare_trajectory stepfis)

# No ui folder includes a layer above it (document < models < views < app).
add_test(NAME ui_layers COMMAND ${CMAKE_COMMAND} -DUI_DIR=${PROJECT_SOURCE_DIR}/ui -P ${CMAKE_CURRENT_SOURCE_DIR}/check_ui_layers.cmake)
set_tests_properties(ui_layers PROPERTIES LABELS gui)

# The real window with the OpenGL 3-D surface, rendered once to a PNG under a
# virtual X server (only where xvfb-run exists).
find_program(STEPFIS_XVFB_RUN xvfb-run)
if(STEPFIS_XVFB_RUN)
  add_test(NAME workbench_screenshot_gl
           COMMAND ${STEPFIS_XVFB_RUN} -a $<TARGET_FILE:stepfis-workbench>
                   --model ${PROJECT_SOURCE_DIR}/fis_models/paper-target-subject.json
                   --screenshot ${CMAKE_CURRENT_BINARY_DIR}/workbench-screenshot.png --screenshot-panel surface)
  # Settings (recent files) and autosave stay in the build tree, not the user's home.
  set_tests_properties(workbench_screenshot_gl PROPERTIES LABELS gui TIMEOUT 120
                       ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg-config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg-data"
                       PASS_REGULAR_EXPRESSION "wrote .*workbench-screenshot.png \\(1400x900\\)")
endif()
