# SPDX-License-Identifier: GPL-3.0-or-later
# Install rules: the headers, a relocatable package config exporting
# CGAL::Surface_mesh_fairing, and the license and history. Header-only, so the
# config is architecture-independent and goes below share/.
include(CMakePackageConfigHelpers)

set(SMF_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/Surface_mesh_fairing" CACHE STRING
    "Where Surface_mesh_fairingConfig.cmake is installed, relative to the prefix")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/CGAL" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
        FILES_MATCHING PATTERN "*.h")
install(TARGETS Surface_mesh_fairing EXPORT Surface_mesh_fairingTargets)
install(EXPORT Surface_mesh_fairingTargets NAMESPACE CGAL:: DESTINATION "${SMF_INSTALL_CMAKEDIR}")

configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/Surface_mesh_fairingConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/Surface_mesh_fairingConfig.cmake"
                              INSTALL_DESTINATION "${SMF_INSTALL_CMAKEDIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/Surface_mesh_fairingConfigVersion.cmake"
                                 COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/Surface_mesh_fairingConfig.cmake"
              "${PROJECT_BINARY_DIR}/Surface_mesh_fairingConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/smf_eigen3_version.cmake"
        DESTINATION "${SMF_INSTALL_CMAKEDIR}")

install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" "${PROJECT_SOURCE_DIR}/CHANGES.md" "${PROJECT_SOURCE_DIR}/README.md"
        DESTINATION "${CMAKE_INSTALL_DOCDIR}")
