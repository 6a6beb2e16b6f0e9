cmake_minimum_required(VERSION 3.21)
# The version is pyproject.toml's, the one place it is written.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml" MLCBS_VERSION_LINE REGEX "^version = \"[^\"]+\"" LIMIT_COUNT 1)
string(REGEX REPLACE "^version = \"([^\"]+)\".*" "\\1" MLCBS_VERSION "${MLCBS_VERSION_LINE}")
project(mlcbs VERSION ${MLCBS_VERSION} LANGUAGES CXX)

# One build for everything: the core library, the standalone executable `mlcbs`, the Python module (under
# scikit-build-core, or when pybind11 is found), and the C++ tests.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MLCBS_BUILD_TESTS "Build the C++ tests" ${PROJECT_IS_TOP_LEVEL})
if(SKBUILD)
  set(MLCBS_BUILD_TESTS OFF)
endif()

find_package(Python COMPONENTS Interpreter Development.Module QUIET)

# Eigen: the system's when CMake finds it, else the one of the PyPI wheel cmeel-eigen (pip install cmeel-eigen),
# which lives in <site-packages>/cmeel.prefix of the running Python.
find_package(Eigen3 3.3 CONFIG QUIET)
if(NOT Eigen3_FOUND AND Python_Interpreter_FOUND)
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -c
            "import sys, pathlib; print(';'.join(str(pathlib.Path(p) / 'cmeel.prefix') for p in sys.path if (pathlib.Path(p) / 'cmeel.prefix').is_dir()))"
    OUTPUT_VARIABLE MLCBS_CMEEL_PREFIXES OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND CMAKE_PREFIX_PATH ${MLCBS_CMEEL_PREFIXES})
  find_package(Eigen3 3.3 CONFIG QUIET)
endif()
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "Eigen 3 not found: install it (apt install libeigen3-dev) or `pip install cmeel-eigen`.")
endif()

# pip builds in a new isolated environment each time, so the headers of Eigen (cmeel-eigen) and pybind11 move and
# every file would compile again. Under scikit-build-core they are read from copies in the build tree, which keep
# their timestamps while their content is the same: a second `pip install` reuses the first one's build.
function(mlcbs_stable_includes target)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  string(REPLACE "::" "_" name "${target}")
  set(copies "")
  set(i 0)
  foreach(dir IN LISTS dirs)
    set(copy "${CMAKE_BINARY_DIR}/stable-include/${name}/${i}")
    file(GLOB_RECURSE headers RELATIVE "${dir}" "${dir}/*")
    foreach(header IN LISTS headers)
      get_filename_component(parent "${copy}/${header}" DIRECTORY)
      file(MAKE_DIRECTORY "${parent}")
      file(COPY_FILE "${dir}/${header}" "${copy}/${header}" ONLY_IF_DIFFERENT)
    endforeach()
    list(APPEND copies "${copy}")
    math(EXPR i "${i} + 1")
  endforeach()
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${copies}")
endfunction()
if(SKBUILD)
  mlcbs_stable_includes(Eigen3::Eigen)
endif()

# CI builds with MLCBS_WERROR=ON so that a new warning fails the build instead of scrolling past.
option(MLCBS_WERROR "Treat compiler warnings as errors" OFF)
# MLCBS_SANITIZE=ON instruments every target with ASan + UBSan (gcc or clang); any report aborts the process.
option(MLCBS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The parser fuzz driver (tests/fuzz), for the sanitizer job; off in normal builds.
option(MLCBS_BUILD_FUZZ "Build the map/scenario parser fuzz driver" OFF)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra)
  if(MLCBS_WERROR)
    add_compile_options(-Werror)
  endif()
  if(MLCBS_SANITIZE)
    # _GLIBCXX_ASSERTIONS adds bounds checks on std containers, which ASan misses inside a vector's capacity.
    set(MLCBS_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_compile_options(${MLCBS_SANITIZER_FLAGS} -D_GLIBCXX_ASSERTIONS)
    add_link_options(${MLCBS_SANITIZER_FLAGS})
  endif()
elseif(MLCBS_WERROR OR MLCBS_SANITIZE)
  message(FATAL_ERROR "MLCBS_WERROR and MLCBS_SANITIZE need gcc or clang")
endif()

# The engine, the executable and the Python module (cpp/CMakeLists.txt). Their objects live in the build's cpp/
# folder, which scikit-build-core keeps when a new isolated build environment makes it clear the top folder's CMake
# files: with the stable headers above, a second `pip install` recompiles nothing.
add_subdirectory(cpp)

if(MLCBS_BUILD_TESTS)
  enable_testing()
  file(GLOB MLCBS_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/cpp/*.cpp)
  add_executable(mlcbs_tests ${MLCBS_TEST_SOURCES})
  target_link_libraries(mlcbs_tests PRIVATE mlcbs_solver)
  target_compile_definitions(mlcbs_tests PRIVATE MLCBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME mlcbs_tests COMMAND mlcbs_tests)
endif()

if(MLCBS_BUILD_FUZZ)
  add_executable(fuzz_parsers tests/fuzz/fuzz_parsers.cpp)
  target_link_libraries(fuzz_parsers PRIVATE mlcbs_learning)
endif()
