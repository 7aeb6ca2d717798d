# `cmake --install` layout: headers under include/fxrt/, every module library, the
# `fxrt` CLI, and a CMake package so another project can find_package(fxrt) and link
# fxrt::fxrt (an INTERFACE target over all modules). tests/install proves it works.
include(CMakePackageConfigHelpers)

get_property(fxrt_modules GLOBAL PROPERTY FXRT_MODULES)

# Static modules carry their private link dependencies into the export; any of those
# that is a target built here (a helper library a module links that is not itself a
# module) must be installed and exported too, or CMake refuses to generate.
set(fxrt_export_targets ${fxrt_modules})
set(fxrt_pending ${fxrt_modules})
while(fxrt_pending)
  list(POP_FRONT fxrt_pending current)
  get_target_property(current_links ${current} LINK_LIBRARIES)
  get_target_property(current_iface ${current} INTERFACE_LINK_LIBRARIES)
  foreach(dep IN LISTS current_links current_iface)
    if(dep MATCHES "^\\$<" OR NOT TARGET "${dep}")
      continue()
    endif()
    get_target_property(dep_imported ${dep} IMPORTED)
    get_target_property(dep_aliased ${dep} ALIASED_TARGET)
    if(dep_aliased)
      set(dep ${dep_aliased})
    endif()
    if(dep_imported OR dep IN_LIST fxrt_export_targets)
      continue()
    endif()
    list(APPEND fxrt_export_targets ${dep})
    list(APPEND fxrt_pending ${dep})
  endforeach()
endwhile()

add_library(fxrt_all INTERFACE)
add_library(fxrt::fxrt ALIAS fxrt_all)
set_target_properties(fxrt_all PROPERTIES EXPORT_NAME fxrt)
target_link_libraries(fxrt_all INTERFACE ${fxrt_modules})

set(FXRT_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/fxrt")
install(TARGETS ${fxrt_export_targets} fxrt_all
  EXPORT fxrtTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
  INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
if(TARGET fxrt_cli)
  # Exported as fxrt::cli, so consumers' fxrt_add_effect_tests() (FxrtEffectTests.cmake) run
  # the installed `fxrt`.
  set_target_properties(fxrt_cli PROPERTIES EXPORT_NAME cli)
  install(TARGETS fxrt_cli EXPORT fxrtTargets RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()
install(DIRECTORY "${PROJECT_SOURCE_DIR}/src/fxrt/"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/fxrt"
  FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp" PATTERN "*.inc")
# Shipped effects and their includes, so installed tools have something to run.
if(EXISTS "${PROJECT_SOURCE_DIR}/effects")
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/effects/" DESTINATION "${CMAKE_INSTALL_DATADIR}/fxrt/effects")
endif()

install(EXPORT fxrtTargets NAMESPACE fxrt:: DESTINATION "${FXRT_INSTALL_CMAKEDIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/fxrtConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/fxrtConfig.cmake"
  INSTALL_DESTINATION "${FXRT_INSTALL_CMAKEDIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/fxrtConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/fxrtConfig.cmake" "${PROJECT_BINARY_DIR}/fxrtConfigVersion.cmake"
  "${PROJECT_SOURCE_DIR}/cmake/FxrtDependencies.cmake" "${PROJECT_SOURCE_DIR}/cmake/FxrtEffectTests.cmake"
  DESTINATION "${FXRT_INSTALL_CMAKEDIR}")
