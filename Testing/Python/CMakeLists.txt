# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
# The documented chip derivation, written out independently, gives the C++ test vector.
add_test(NAME python.chip-derivation
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestChipDerivation.py"
    "${CMAKE_CURRENT_SOURCE_DIR}/../Core/TestChipSequence.cxx")
set_tests_properties(python.chip-derivation PROPERTIES LABELS "python;core")

# Everything below imports the wrapped package.
if (NOT SWM_WRAP_PYTHON)
  return ()
endif ()

set(swm_pythonpath "${CMAKE_BINARY_DIR}/${SWM_PYTHON_DESTINATION}")

# The wrapped classes import in Debian's own Python.
add_test(NAME python.import
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestImport.py" "${SWM_DATA_DIR}")
set_tests_properties(python.import PROPERTIES
  ENVIRONMENT "PYTHONPATH=${swm_pythonpath}"
  LABELS "python")

# The package's plain-Python functions, in Debian's Python and in pvpython.
add_test(NAME python.pipeline-functions
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPipelineFunctions.py"
    "${SWM_DATA_DIR}")
set_tests_properties(python.pipeline-functions PROPERTIES
  ENVIRONMENT "PYTHONPATH=${swm_pythonpath}"
  LABELS "python")


# The ParaView proxies, through the plugin, in pvpython.
if (SWM_BUILD_PARAVIEW_PLUGIN)
  find_program(SWM_PVPYTHON pvpython REQUIRED)
  add_test(NAME paraview.proxies
    COMMAND "${SWM_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewProxies.py"
      "$<TARGET_FILE:SpectralWatermark>" "${SWM_DATA_DIR}")
  set_tests_properties(paraview.proxies PROPERTIES LABELS "paraview")
  # The same proxies in pvbatch, ParaView's batch engine (one rank, without mpirun).
  find_program(SWM_PVBATCH pvbatch REQUIRED)
  add_test(NAME paraview.pvbatch
    COMMAND "${SWM_PVBATCH}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewProxies.py"
      "$<TARGET_FILE:SpectralWatermark>" "${SWM_DATA_DIR}")
  set_tests_properties(paraview.pvbatch PROPERTIES LABELS "paraview")
  # The same proxies in pvbatch on two MPI ranks: each filter gathers its input onto rank 0.
  set(swm_mpi_as_root "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  if (MPIEXEC_EXECUTABLE)
    add_test(NAME mpi.pvbatch
      COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} 2
        "${SWM_PVBATCH}" --force-offscreen-rendering
        "${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewProxies.py"
        "$<TARGET_FILE:SpectralWatermark>" "${SWM_DATA_DIR}")
    set_tests_properties(mpi.pvbatch PROPERTIES
      ENVIRONMENT "${swm_mpi_as_root}" LABELS "mpi;paraview")
  endif ()
  # A pvpython client on pvserver (Connect, the plugin loaded with remote=True): one rank, and
  # two under mpiexec, against the builtin session bit for bit.
  find_program(SWM_PVSERVER pvserver REQUIRED)
  add_test(NAME paraview.pvserver
    COMMAND "${SWM_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestServerSession.py"
      "$<TARGET_FILE:SpectralWatermark>" "${SWM_DATA_DIR}" "${SWM_PVSERVER}")
  set_tests_properties(paraview.pvserver PROPERTIES LABELS "paraview" TIMEOUT 600)
  if (MPIEXEC_EXECUTABLE)
    add_test(NAME mpi.pvserver
      COMMAND "${SWM_PVPYTHON}" --force-offscreen-rendering
        "${CMAKE_CURRENT_SOURCE_DIR}/TestServerSession.py"
        "$<TARGET_FILE:SpectralWatermark>" "${SWM_DATA_DIR}" "${SWM_PVSERVER}"
        "${MPIEXEC_EXECUTABLE}")
    set_tests_properties(mpi.pvserver PROPERTIES LABELS "mpi;paraview" TIMEOUT 600)
    # The whole pipeline in pvbatch on two ranks, the mesh and the suspect redistributed, against
    # the serial pvbatch run bit for bit.
    add_test(NAME mpi.pvbatch-redistributed
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDistributedPipeline.py"
        "${SWM_PVBATCH}" "${MPIEXEC_EXECUTABLE}" "$<TARGET_FILE:SpectralWatermark>"
        "${SWM_DATA_DIR}/bunny_libigl_3485v.off")
    set_tests_properties(mpi.pvbatch-redistributed PROPERTIES LABELS "mpi;paraview" TIMEOUT 900)
    # The same at the size of the paper's horse, which is not bundled (Data/SOURCES.md): the
    # 34,835-vertex bunny.
    add_test(NAME mpi.pvbatch-redistributed-34835v
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDistributedPipeline.py"
        "${SWM_PVBATCH}" "${MPIEXEC_EXECUTABLE}" "$<TARGET_FILE:SpectralWatermark>"
        "${SWM_DATA_DIR}/bunny_closed_34835v.off")
    set_tests_properties(mpi.pvbatch-redistributed-34835v PROPERTIES
      LABELS "mpi;paraview" TIMEOUT 900)
    # The README's pvbatch example on one rank and on two: the same files, read back.
    add_test(NAME mpi.example-pvbatch
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPvbatchExample.py"
        "${SWM_PVBATCH}" "${MPIEXEC_EXECUTABLE}" "$<TARGET_FILE:SpectralWatermark>"
        "$<TARGET_FILE:spectral-watermark>" "${PROJECT_SOURCE_DIR}/examples/pvbatch_embed.py"
        "${SWM_DATA_DIR}/bunny_libigl_3485v.off")
    set_tests_properties(mpi.example-pvbatch PROPERTIES
      LABELS "mpi;paraview;examples" TIMEOUT 600)
  endif ()
  add_test(NAME paraview.proxy-names
    COMMAND "${SWM_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestProxyNames.py"
      "$<TARGET_FILE:SpectralWatermark>" "${PROJECT_SOURCE_DIR}/ParaViewPlugin"
      "${PROJECT_BINARY_DIR}/ParaViewPlugin")
  set_tests_properties(paraview.proxy-names PROPERTIES LABELS "paraview")
  add_test(NAME paraview.import
    COMMAND "${SWM_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestImport.py" "${SWM_DATA_DIR}")
  set_tests_properties(paraview.import PROPERTIES
    ENVIRONMENT "PYTHONPATH=${swm_pythonpath}"
    LABELS "python;paraview")
  add_test(NAME paraview.pipeline-functions
    COMMAND "${SWM_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestPipelineFunctions.py" "${SWM_DATA_DIR}")
  set_tests_properties(paraview.pipeline-functions PROPERTIES
    ENVIRONMENT "PYTHONPATH=${swm_pythonpath}"
    LABELS "python;paraview")
endif ()

# The pvpython example of Wrapping/ParaView, on files the CLI made: embed, attack, then read.
if (SWM_BUILD_PARAVIEW_PLUGIN)
  add_test(NAME paraview.example-extract-pipeline
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestExtractPipelineExample.py"
      "${SWM_PVPYTHON}" "$<TARGET_FILE:spectral-watermark>" "$<TARGET_FILE:SpectralWatermark>"
      "${PROJECT_SOURCE_DIR}/Wrapping/ParaView/extract_pipeline.py" "${SWM_DATA_DIR}")
  set_tests_properties(paraview.example-extract-pipeline PROPERTIES LABELS "paraview;examples")
endif ()

# The examples of examples/, as users run them: plain Python, pvpython, and the ParaView
# pipeline with its picture of the residual, compared with the baseline image.
add_test(NAME examples.python
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/examples/embed_and_extract.py"
    "${SWM_DATA_DIR}/bunny_libigl_3485v.off")
set_tests_properties(examples.python PROPERTIES
  ENVIRONMENT "PYTHONPATH=${swm_pythonpath}"
  LABELS "python;examples")
if (SWM_BUILD_PARAVIEW_PLUGIN)
  add_test(NAME examples.pvpython
    COMMAND "${SWM_PVPYTHON}" --force-offscreen-rendering
      "${PROJECT_SOURCE_DIR}/examples/embed_and_extract.py" "${SWM_DATA_DIR}/bunny_libigl_3485v.off")
  set_tests_properties(examples.pvpython PROPERTIES
    ENVIRONMENT "PYTHONPATH=${swm_pythonpath}"
    LABELS "paraview;examples")
  set(swm_residual_image "${CMAKE_CURRENT_BINARY_DIR}/paraview_pipeline_residual.png")
  add_test(NAME examples.paraview-pipeline
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunWithXvfb.py"
      --compare "${swm_residual_image}"
        "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline/paraview_pipeline_residual.png" 10
      -- "${SWM_PVPYTHON}" "${PROJECT_SOURCE_DIR}/examples/paraview_pipeline.py"
      --plugin "$<TARGET_FILE:SpectralWatermark>"
      --mesh "${SWM_DATA_DIR}/bunny_libigl_3485v.off" --screenshot "${swm_residual_image}")
  set_tests_properties(examples.paraview-pipeline PROPERTIES
    ENVIRONMENT "PYTHONPATH=${swm_pythonpath}"
    LABELS "paraview;examples;gui")
endif ()

# ParaView itself, under Xvfb: the GUI loads the plugin and runs the whole pipeline.
if (SWM_BUILD_PARAVIEW_PLUGIN)
  find_program(SWM_PARAVIEW paraview REQUIRED)
  set(swm_gui_result "${CMAKE_CURRENT_BINARY_DIR}/gui_pipeline.txt")
  add_test(NAME gui.pipeline
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunWithXvfb.py"
      --expect "${swm_gui_result}" "0xc0ffee 0 1"
      --compare "${swm_gui_result}.png"
        "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline/gui_pipeline_residual.png" 10
      -- "${SWM_PARAVIEW}" "--script=${PROJECT_SOURCE_DIR}/Testing/GUI/TestParaViewGUI.py" --exit)
  set_tests_properties(gui.pipeline PROPERTIES
    ENVIRONMENT "SWM_PLUGIN=$<TARGET_FILE:SpectralWatermark>;SWM_MESH=${SWM_DATA_DIR}/bunny_libigl_3485v.off;SWM_RESULT=${swm_gui_result};PYTHONPATH=${swm_pythonpath}"
    LABELS "gui;paraview"
    TIMEOUT 600)
endif ()

# The demo state: pvpython opens it from the project's root and from elsewhere; the GUI opens
# it from the root with the plugin autoloaded through PV_PLUGIN_PATH, as the README says.
if (SWM_BUILD_PARAVIEW_PLUGIN)
  set(swm_demo_state "${PROJECT_SOURCE_DIR}/Wrapping/ParaView/watermark_demo.pvsm")
  add_test(NAME paraview.demo-state
    COMMAND "${SWM_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestDemoState.py"
      "$<TARGET_FILE:SpectralWatermark>" "${swm_demo_state}" "${SWM_DATA_DIR}")
  set_tests_properties(paraview.demo-state PROPERTIES LABELS "paraview;examples")
  set(swm_state_result "${CMAKE_CURRENT_BINARY_DIR}/gui_demo_state.txt")
  add_test(NAME gui.demo-state
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunWithXvfb.py"
      --expect "${swm_state_result}" "0xc0ffee 0 1 2 views"
      -- "${SWM_PARAVIEW}" "--script=${PROJECT_SOURCE_DIR}/Testing/GUI/TestDemoStateGUI.py" --exit)
  set_tests_properties(gui.demo-state PROPERTIES
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:SpectralWatermark>;SWM_STATE=Wrapping/ParaView/watermark_demo.pvsm;SWM_RESULT=${swm_state_result}"
    LABELS "gui;paraview"
    TIMEOUT 600)
endif ()

# RunWithXvfb.py writes ParaView a settings file, which ParaView names after its full version.
if (SWM_BUILD_PARAVIEW_PLUGIN)
  set_property(TEST examples.paraview-pipeline gui.pipeline gui.demo-state
    APPEND PROPERTY ENVIRONMENT "SWM_PARAVIEW_VERSION=${ParaView_VERSION}")
endif ()
