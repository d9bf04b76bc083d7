# Project-wide target conventions: C++20, -Wall -Wextra -Werror on our own
# code only (third-party headers come in as SYSTEM includes), optional
# sanitizers from the preset.
set(NBVSCOUT_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined")

function(nbvscout_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wshadow
                                           -Wconversion -Wno-sign-conversion)
  if(NBVSCOUT_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${NBVSCOUT_SANITIZE}
                                             -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${NBVSCOUT_SANITIZE})
  endif()
endfunction()

# nbvscout_library(NAME SOURCES... [DEPS ...]) — one static library per folder.
function(nbvscout_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  nbvscout_defaults(${name})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
endfunction()

# Tests that measure real time (labels hil, deadline, e2e, fuzz, and the
# real-time system tests) hold the CTest resource lock "realtime", so CTest
# never runs two of them at once on the two cores: each gets a core while
# the plain unit tests fill the other. The browser tests (headless Chromium)
# hold it too: Chromium's bursts would take both cores from a timed test.
set(NBVSCOUT_REALTIME_LABELS hil deadline e2e fuzz realtime browser)

# nbvscout_test(NAME SOURCES... [DEPS ...] [LABELS ...]) — one GoogleTest binary,
# each TEST registered with CTest under the given labels.
function(nbvscout_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  nbvscout_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    NBVSCOUT_DATA_DIR="${NBVSCOUT_DATA_DIR}"
    NBVSCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} DISCOVERY_TIMEOUT 60)
  # gtest_discover_tests loses list-valued properties (a second label would
  # become a property name), so the discovered tests are labelled by a
  # script CTest runs after the discovery script.
  set(lock "")
  foreach(label IN LISTS ARG_LABELS)
    if(label IN_LIST NBVSCOUT_REALTIME_LABELS)
      set(lock " RESOURCE_LOCK realtime")
    endif()
  endforeach()
  set(labels_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  file(WRITE "${labels_script}"
       "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\"${lock})\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_script}")
endfunction()
