# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
# The attack filters' proxies are made from the attack table (Filters/swmAttackTable.cxx), so
# that an attack is described once.
add_executable(swm-attack-proxies GenerateAttackProxies.cxx)
target_link_libraries(swm-attack-proxies PRIVATE SpectralWatermark::Filters)
target_compile_options(swm-attack-proxies PRIVATE ${swm_warning_flags})
set(swm_attack_xml "${CMAKE_CURRENT_BINARY_DIR}/MeshAttacks.xml")
add_custom_command(
  OUTPUT  "${swm_attack_xml}"
  COMMAND swm-attack-proxies "${swm_attack_xml}"
  DEPENDS swm-attack-proxies
  COMMENT "Making the attack proxies from the attack table")
add_custom_target(swm_attack_proxies_xml DEPENDS "${swm_attack_xml}")

paraview_add_plugin(SpectralWatermark
  VERSION            "${PROJECT_VERSION}"
  MODULES            ${swm_module_names}
  SERVER_MANAGER_XML
    ConnectivityResample.xml
    MeshAlignPowell.xml
    "${swm_attack_xml}"
    MeshDistortion.xml
    OFFMeshReader.xml
    SpectralWatermarkEmbed.xml
    SpectralWatermarkExtract.xml
    WatermarkCarrier.xml
    WatermarkPatchFilter.xml)
# Every target of the plugin that reads the XML (the server-manager sources, the help) waits
# for it.
foreach (swm_plugin_target IN ITEMS SpectralWatermark SpectralWatermark_server_manager
    SpectralWatermark_doc SpectralWatermark_qch)
  if (TARGET ${swm_plugin_target})
    add_dependencies(${swm_plugin_target} swm_attack_proxies_xml)
  endif ()
endforeach ()

# ParaView assumes the plugin sits one folder below the libraries; ours is in ParaView's own
# layout (lib/paraview-X.Y/plugins/SpectralWatermark), so the installed plugin is told where
# the module's library is.
# What a packager put in CMAKE_INSTALL_RPATH is kept.
file(RELATIVE_PATH swm_plugin_to_lib
  "${CMAKE_INSTALL_PREFIX}/${SWM_PLUGIN_DESTINATION}/SpectralWatermark"
  "${CMAKE_INSTALL_FULL_LIBDIR}")
set_target_properties(SpectralWatermark PROPERTIES
  INSTALL_RPATH "$ORIGIN/${swm_plugin_to_lib};${CMAKE_INSTALL_RPATH}")
