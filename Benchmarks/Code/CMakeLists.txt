# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
# swm-bench-code: the channel codes' bit error rates on a simulated channel, side by side.
add_executable(swm-bench-code CodeBenchmark.cxx)
target_link_libraries(swm-bench-code PRIVATE swm_core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(swm-bench-code PRIVATE ${swm_warning_flags})
