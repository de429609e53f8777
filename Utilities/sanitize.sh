#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
# The core and filter tests under AddressSanitizer (with its leak checker) and
# UndefinedBehaviorSanitizer, and the libFuzzer targets, in build-sanitize/ with clang.
# Run after Utilities/setup.sh, which installs what this needs.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DSWM_SANITIZE=ON \
  -DSWM_FUZZ_RUNS="${SWM_FUZZ_RUNS:-30000}"
cmake --build build-sanitize -j"$jobs" \
  --target swmCoreTests swmFilterTests FuzzOFFMeshReader FuzzOBJReader FuzzPLYCheck FuzzVTPReader \
    FuzzReference

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The paper-scale cases (the horse's settings and the 34,835-vertex bunny end to end, a thousand
# keys or unmarked meshes) run in the main build; instrumented, they alone would take most of an
# hour. The channel measurement runs here through its core tests.
ctest --test-dir build-sanitize -L 'core|filters|fuzz' -j"$jobs" --output-on-failure \
  -E 'Horse|LargeBunny|AsInThePaper|BeyondThePaper|SurvivesNoiseSmoothing|WrongKeysAndTheOriginal|AThousandUnmarked|TheChannelIsMeasured|ProgressAndAbort|ClosedBunny'
