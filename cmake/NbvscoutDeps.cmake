# Third-party libraries the onboard code links, as nbvscout::<name> targets.
#
# On the host they come from Debian's -dev packages (CMake config or
# pkg-config). In cross builds (toolchain/*.cmake) the target architecture's
# runtime package supplies the shared library (Debian multi-arch, under
# NBVSCOUT_TARGET_LIBDIR) and the host's -dev package supplies the headers,
# which are architecture-independent: they are exposed through a staging
# folder of links, so the host's /usr/include never enters the target's
# search path.
function(nbvscout_cross_library name soname)
  cmake_parse_arguments(ARG "" "" "HEADERS" ${ARGN})
  set(stage ${CMAKE_BINARY_DIR}/host-headers/${name})
  file(MAKE_DIRECTORY ${stage})
  foreach(h IN LISTS ARG_HEADERS)
    get_filename_component(leaf ${h} NAME)
    file(CREATE_LINK /usr/include/${h} ${stage}/${leaf} SYMBOLIC)
  endforeach()
  set(lib ${NBVSCOUT_TARGET_LIBDIR}/${soname})
  if(NOT EXISTS ${lib})
    message(FATAL_ERROR "${lib} is missing: scripts/cross-test installs the target's runtime packages")
  endif()
  add_library(nbvscout::${name} SHARED IMPORTED GLOBAL)
  set_target_properties(nbvscout::${name} PROPERTIES IMPORTED_LOCATION ${lib}
                        INTERFACE_INCLUDE_DIRECTORIES ${stage})
  # Headers of a system library: no -Werror on them.
  set_property(TARGET nbvscout::${name} PROPERTY INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${stage})
endfunction()

if(CMAKE_CROSSCOMPILING)
  if(NOT NBVSCOUT_TARGET_LIBDIR)
    message(FATAL_ERROR "the toolchain file must set NBVSCOUT_TARGET_LIBDIR")
  endif()
  nbvscout_cross_library(yaml-cpp libyaml-cpp.so.0.7 HEADERS yaml-cpp)
  nbvscout_cross_library(libserial libserial.so.1 HEADERS libserial)
  nbvscout_cross_library(sodium libsodium.so.23 HEADERS sodium sodium.h)
else()
  find_package(yaml-cpp REQUIRED)
  add_library(nbvscout::yaml-cpp ALIAS yaml-cpp)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBSERIAL REQUIRED IMPORTED_TARGET GLOBAL libserial)
  add_library(nbvscout::libserial ALIAS PkgConfig::LIBSERIAL)
  pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET GLOBAL libsodium)
  add_library(nbvscout::sodium ALIAS PkgConfig::SODIUM)
endif()
