#!/usr/bin/env bash
# Builds with AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/ and runs the suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSEATFE_SANITIZE=ON \
  -DSEATFE_BUILD_BENCH=OFF > build-asan.log 2>&1 || { cat build-asan.log; exit 1; }
cmake --build build-asan -j"$(nproc)"
# allocator_may_return_null: a failed malloc returns NULL as glibc's does, instead of ASan's
# abort (liblcm asks realloc for 2^64 - 2^31 bytes when a hub sends a channel length of 2^31 - 1,
# and handles the NULL: the consumers' test of a broken-off hub)
export LCM_DEFAULT_URL=memq:// ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS=suppressions=$PWD/tests/sanitize/lsan.supp
# Excluded: the consumer test (it installs and builds an outside project), and the LCM
# transport tests: under ASan the handler's user_data that Debian's uninstrumented liblcm 1.3.1
# hands back to its own header code (lcm-cpp-impl.hpp:88) reads as null, which points at a
# use-after-free inside liblcm's dispatch (freed memory keeps its old value without ASan, so the
# Release tests pass). The comparator's CLI test subscribes through the same dispatch (UBSan
# reports the handler object there, lcm-cpp-impl.hpp:108). The hub tests that subscribe with
# lcm-cpp inside the test process meet the same report (the handler's user_data arrives as a
# small integer under the sanitizers only); the hub itself runs under ASan in
# Hub.FeedsTheLiveDashboard (seatfe hub, solve and replay all instrumented, the subscriber in
# Python), which is kept. The sweep under mpirun: Open MPI leaves its own allocations at
# MPI_Finalize (ompi_op_base_op_select and plug-ins it has unloaded), which LeakSanitizer
# reports against the process; the same sweep runs instrumented without mpirun in Sweep.* and
# Cli.SweepStopsOnABadPlanAndSkipsFinishedCases.
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" \
  -E "consumer_find_package|sweep_under_mpirun|LcmTypes.InProcessMemq|LcmTypes.LogFileWriteAndReplay|Cli.ComparesSimulationWithExperimentAndCountsFaults|Hub.RelaysTenThousandMessagesWithoutLoss|Hub.CarriesReplayedFramesAcrossProcesses|Hub.DropsBadClientsAndKeepsServing|Hub.CarriesEveryMessageType|Hub.APathologicalPatternDoesNotStallIt|Hub.ASubscriberThatStopsReadingIsClosedAndHoldsNobodyUp|Hub.RecordedByLcmLoggerAndReplayedByLcmLogplayer"
