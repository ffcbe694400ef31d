// coverage_dump(): one .dat file a context (coverage_dump.hpp).
#include "sim/rtl/coverage_dump.hpp"

#include <verilated.h>

#include <atomic>
#include <cstdlib>
#include <string>

#include <unistd.h>

#if defined(RBCVR_COVERAGE_DUMP)
#include <verilated_cov.h>
#endif

namespace rbcvr::sim {

void coverage_dump([[maybe_unused]] VerilatedContext& ctx, [[maybe_unused]] const char* model) {
#if defined(RBCVR_COVERAGE_DUMP)
  const char* dir = std::getenv("RBCVR_COVERAGE_DIR");
  if (!dir || !*dir) return;
  // A process-wide count: contexts may be destroyed on several threads.
  static std::atomic<unsigned long> count{0};
  std::string name = model && *model ? model : "model";
  for (char& c : name)
    if (c == '/' || c == ' ') c = '_';
  const std::string path = std::string(dir) + "/" + name + "-" + std::to_string(long(getpid())) + "-" +
                           std::to_string(count.fetch_add(1)) + ".dat";
  ctx.coveragep()->write(path.c_str());
#endif
}

}  // namespace rbcvr::sim
