# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
add_test(NAME cli
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestCommandLine.py"
    "$<TARGET_FILE:spectral-watermark>" "${SWM_DATA_DIR}")
set_tests_properties(cli PROPERTIES LABELS "cli")

# The quick benchmark: the paper's experiments must lose no bit (a few minutes).
add_test(NAME bench.quick
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBenchQuick.py"
    "$<TARGET_FILE:spectral-watermark>")
set_tests_properties(bench.quick PROPERTIES LABELS "bench" TIMEOUT 900)

# The scale benchmark's small case: the bundled bunny after two Loop steps, through its carrier
# (two minutes).
add_test(NAME bench.scale-quick
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBenchScale.py"
    "$<TARGET_FILE:spectral-watermark>")
set_tests_properties(bench.scale-quick PROPERTIES LABELS "bench" TIMEOUT 900)

# The committed scale report is what its raw runs give, byte for byte.
add_test(NAME bench.scale-report
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Benchmarks/Scale/scale_benchmark.py"
    --from-raw "${PROJECT_SOURCE_DIR}/Documentation/scale-raw.json"
    --out "${CMAKE_CURRENT_BINARY_DIR}/scale")
add_test(NAME bench.scale-report-matches
  COMMAND "${CMAKE_COMMAND}" -E compare_files
    "${CMAKE_CURRENT_BINARY_DIR}/scale/scale.md" "${PROJECT_SOURCE_DIR}/Documentation/scale.md")
set_tests_properties(bench.scale-report PROPERTIES LABELS "bench" FIXTURES_SETUP swm_scale_report)
set_tests_properties(bench.scale-report-matches PROPERTIES
  LABELS "bench" FIXTURES_REQUIRED swm_scale_report)

# The benchmark programs run, and the methods they time agree (their times are only printed).
add_test(NAME bench.programs
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBenchPrograms.py"
    "$<TARGET_FILE:swm-bench-rays>" "$<TARGET_FILE:swm-bench-remesh>"
    "$<TARGET_FILE:swm-bench-code>" "${SWM_DATA_DIR}")
set_tests_properties(bench.programs PROPERTIES LABELS "bench")

# The grid's hardest cells (50% crop, Loop, 50 smoothing steps), one test per bundled model of
# the grid, at the geometric protocol (about a minute each; the bunny a few).
foreach(model IN ITEMS bunny boot human elephant spot)
  add_test(NAME bench.hardest-cells.${model}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBenchHardestCells.py"
      "$<TARGET_FILE:spectral-watermark>" "${SWM_DATA_DIR}" ${model})
  set_tests_properties(bench.hardest-cells.${model} PROPERTIES LABELS "bench" TIMEOUT 1500)
endforeach()

# Batch mode over a folder tree: the manifest, resumption, kills and refusals (a minute).
add_test(NAME cli.batch
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBatch.py"
    "$<TARGET_FILE:spectral-watermark>" "${SWM_DATA_DIR}")
set_tests_properties(cli.batch PROPERTIES LABELS "cli" TIMEOUT 900)

# The same on two MPI ranks, against the serial run, where the program has MPI.
if (TARGET VTK::ParallelMPI AND MPIEXEC_EXECUTABLE)
  add_test(NAME mpi.batch
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBatch.py"
      "$<TARGET_FILE:spectral-watermark>" "${SWM_DATA_DIR}" "${MPIEXEC_EXECUTABLE}")
  set_tests_properties(mpi.batch PROPERTIES LABELS "mpi" TIMEOUT 900)
endif ()

# The committed cluster report is what its raw runs give: the model refitted from
# Documentation/cluster-raw.json must write Documentation/cluster.md byte for byte.
add_test(NAME bench.cluster-report
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Benchmarks/Cluster/cluster_benchmark.py"
    --from-raw "${PROJECT_SOURCE_DIR}/Documentation/cluster-raw.json"
    --out "${CMAKE_CURRENT_BINARY_DIR}/cluster.md")
add_test(NAME bench.cluster-report-matches
  COMMAND "${CMAKE_COMMAND}" -E compare_files
    "${CMAKE_CURRENT_BINARY_DIR}/cluster.md" "${PROJECT_SOURCE_DIR}/Documentation/cluster.md")
set_tests_properties(bench.cluster-report PROPERTIES LABELS "bench" FIXTURES_SETUP swm_cluster_report)
set_tests_properties(bench.cluster-report-matches PROPERTIES
  LABELS "bench" FIXTURES_REQUIRED swm_cluster_report)
