# The engine in layers, each a folder of cpp/ and a static library that links only the layers below it (a test,
# tests/test_layers.py, checks every #include against these lines): the search never links learning.
function(mlcbs_layer name)
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cpp/${name}/*.cpp)
  add_library(mlcbs_${name} STATIC ${sources})
  target_include_directories(mlcbs_${name} PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
  target_link_libraries(mlcbs_${name} PUBLIC ${ARGN})
endfunction()
mlcbs_layer(core Eigen3::Eigen)                           # grid, instance, paths, constraints, conflicts, CT node
mlcbs_layer(low_level mlcbs_core)                         # space-time A*, MDDs
mlcbs_layer(heuristics mlcbs_low_level)                   # CG, DG, WDG, the cluster bound
mlcbs_layer(reasoning mlcbs_low_level)                    # target, corridor, rectangle reasoning
mlcbs_layer(selection mlcbs_reasoning)                    # conflict selectors and oracles
mlcbs_layer(options mlcbs_selection mlcbs_heuristics)     # the option table, named configurations
mlcbs_layer(search mlcbs_options)                         # the CT search
mlcbs_layer(learning mlcbs_search)                        # features, labels, data sets, models
mlcbs_layer(solver mlcbs_learning)                        # solve(), the stats CSV
# The version (pyproject.toml's) the stats rows record and `mlcbs --version` prints.
target_compile_definitions(mlcbs_solver PUBLIC MLCBS_VERSION="${PROJECT_VERSION}")

# Shipped models (python/mlcbs/shipped_models) are found by the executable in $MLCBS_MODELS_DIR, else in
# <exe>/../share/mlcbs/models (installed below), else, in a plain build, in the source tree (model_file.hpp).
if(NOT SKBUILD)
  set_property(SOURCE ${PROJECT_SOURCE_DIR}/cpp/learning/model_file.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               MLCBS_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/python/mlcbs/shipped_models")
endif()

add_executable(mlcbs_cli cli/main.cpp)
# build/mlcbs, as before the engine moved into this folder.
set_target_properties(mlcbs_cli PROPERTIES OUTPUT_NAME mlcbs RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
target_link_libraries(mlcbs_cli PRIVATE mlcbs_solver)

# The Python module: always under scikit-build-core, and in a plain build when pybind11 can be found.
if(SKBUILD OR Python_Development.Module_FOUND)
  if(Python_Interpreter_FOUND)
    execute_process(COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir OUTPUT_VARIABLE MLCBS_PYBIND11_DIR
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    list(APPEND CMAKE_PREFIX_PATH "${MLCBS_PYBIND11_DIR}")
  endif()
  set(PYBIND11_FINDPYTHON ON)
  if(SKBUILD)
    find_package(pybind11 CONFIG REQUIRED)
    mlcbs_stable_includes(pybind11::pybind11_headers)
  else()
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(pybind11_FOUND)
    file(GLOB MLCBS_BINDING_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cpp/bindings/*.cpp)
    pybind11_add_module(_core ${MLCBS_BINDING_SOURCES})
    target_link_libraries(_core PRIVATE mlcbs_solver)
  endif()
endif()

if(SKBUILD)
  install(TARGETS _core LIBRARY DESTINATION mlcbs)
  install(TARGETS mlcbs_cli RUNTIME DESTINATION "${SKBUILD_SCRIPTS_DIR}")
  # A second copy of the package's models for the executable: the wheel's data folder is the prefix whose
  # bin/ holds the scripts, so they land in <exe>/../share/mlcbs/models.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/mlcbs/shipped_models/ DESTINATION "${SKBUILD_DATA_DIR}/share/mlcbs/models"
          FILES_MATCHING PATTERN "*.json")
else()
  install(TARGETS mlcbs_cli RUNTIME DESTINATION bin)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/mlcbs/shipped_models/ DESTINATION share/mlcbs/models
          FILES_MATCHING PATTERN "*.json")
endif()

