# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks: programs and a library that print and write numbers, never timed tests.
add_subdirectory(Robustness)
add_subdirectory(Spectrum)
add_subdirectory(Rays)
add_subdirectory(Remesh)
add_subdirectory(Code)
