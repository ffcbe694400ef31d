#include "host_sw/backend/vu_backend.hpp"

#include <map>

#include "host_sw/common/error.hpp"

namespace rbcvr {
namespace {

struct Entry {
  std::string summary;
  BackendFactory factory;
};

std::map<std::string, Entry>& registry() {
  static std::map<std::string, Entry> r;
  return r;
}

}  // namespace

void register_backend(const std::string& name, const std::string& summary, BackendFactory factory) {
  registry()[name] = Entry{summary, factory};
}

std::vector<std::string> backend_names() {
  std::vector<std::string> names;
  for (const auto& kv : registry()) names.push_back(kv.first);
  return names;
}

bool has_backend(const std::string& name) { return registry().count(name) != 0; }

std::string backend_summary(const std::string& name) {
  auto it = registry().find(name);
  return it == registry().end() ? std::string() : it->second.summary;
}

std::unique_ptr<VuBackend> make_backend(const std::string& name, const BackendOptions& options) {
  auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& n : backend_names()) known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown backend '" + name + "' (known: " + (known.empty() ? "none registered" : known) + ")");
  }
  if (options.threads < 0) throw Error("backend " + name + ": threads " + std::to_string(options.threads) + " is negative");
  if (options.vus < 1 || options.vus > 2)
    throw Error("backend " + name + ": vus " + std::to_string(options.vus) + " is not 1 or 2");
  if (options.memory_latency < 1 || options.memory_latency > 32)
    throw Error("backend " + name + ": memory latency " + std::to_string(options.memory_latency) +
                " is outside 1..32 clocks");
  return it->second.factory(options);
}

void check_frame(const FrameSetup& s) {
  if (!s.image || !s.weights) throw Error("frame: no memory image or weight table");
  const AddressMap& m = s.image->map;
  if (s.frame.map.bx != m.bx || s.frame.map.by != m.by || s.frame.map.bz != m.bz)
    throw Error("frame: bits [" + std::to_string(s.frame.map.bx) + "," + std::to_string(s.frame.map.by) +
                "," + std::to_string(s.frame.map.bz) + "] do not match the image's [" +
                std::to_string(m.bx) + "," + std::to_string(m.by) + "," + std::to_string(m.bz) + "]");
  if (s.frame.landing_run > kInfiniteLanding)
    throw Error("frame: landing_run " + std::to_string(s.frame.landing_run) + " exceeds 4095");
  for (int t = 0; t < kMaterials; ++t)
    if (s.frame.materials[t] > kReserved)
      throw Error("frame: material " + std::to_string(t) + " property " +
                  std::to_string(s.frame.materials[t]) + " is not 0..3");
}

void check_rays(const std::vector<RayParams>& rays) {
  for (const RayParams& r : rays) {
    // The raypoint counter and the increment SRAM's m entries are 12 bits wide.
    if (r.N < 1 || r.N > kMaxRaypoints)
      throw Error("ray " + std::to_string(r.id) + ": N = " + std::to_string(r.N) + " is not 1..4095");
    for (int s = 0; s < kSkipCodes; ++s)
      if (r.m[s] < 1 || r.m[s] > kMaxRaypoints)
        throw Error("ray " + std::to_string(r.id) + ": m[" + std::to_string(s) + "] = " + std::to_string(r.m[s]) +
                    " is not 1..4095");
  }
}

}  // namespace rbcvr
