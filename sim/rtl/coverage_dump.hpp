// Writes a verilated model's coverage when its harness goes away (the
// coverage build only: -DRBCVR_COVERAGE=ON defines RBCVR_COVERAGE_DUMP).
// Every VerilatedContext keeps its own counts, so each one writes its own
// file, named so that no two contexts of any process collide:
//   $RBCVR_COVERAGE_DIR/<model>-<pid>-<n>.dat
// Without RBCVR_COVERAGE_DIR set nothing is written (a coverage build run
// outside scripts/coverage.sh leaves no files behind).
#pragma once

class VerilatedContext;

namespace rbcvr::sim {

// model: the harness's instance name (part of the file name only).
void coverage_dump(VerilatedContext& ctx, const char* model);

}  // namespace rbcvr::sim
