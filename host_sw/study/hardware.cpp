#include "host_sw/study/hardware.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/common/params.hpp"

namespace rbcvr {

std::map<std::string, DeviceArea> read_area(const std::string& path) {
  using nlohmann::json;
  json j;
  try {
    const std::vector<uint8_t> bytes = read_file(path);
    j = json::parse(bytes.begin(), bytes.end());
  } catch (const json::exception& e) {
    throw Error("area " + path + ": " + e.what());
  }
  if (!j.contains("devices") || !j.at("devices").is_object())
    throw Error("area " + path + ": no \"devices\" object (the area flow's JSON or docs/area_baseline.json)");
  std::map<std::string, DeviceArea> out;
  for (const auto& [name, d] : j.at("devices").items()) {
    DeviceArea a;
    try {
      a.clb = d.at("clb").get<int>();
      a.io = d.at("io").get<int>();
      a.part = d.value("part", "");
    } catch (const json::exception& e) {
      throw Error("area " + path + ": device " + name + ": " + e.what());
    }
    out[name] = a;
  }
  for (const char* need : {"pci", "cache", "vu0"})
    if (!out.count(need)) throw Error("area " + path + ": no device \"" + need + "\"");
  return out;
}

DeviceArea part_capacity(const std::string& part) {
  if (part == "XC4013") return {part, 576, 192};
  if (part == "XC3195A") return {part, 484, 176};
  return {part, 0, 0};
}

namespace {
constexpr int kTagBits = 22;       // a line's tag in the cache device (docs/rtl_cache.md)
constexpr int kRam32BitsPerClb = 32;  // RAM32X1S: one CLB holds 32 bits
}  // namespace

Hardware hardware_of(const SweepConfig& c, const std::map<std::string, DeviceArea>& area) {
  Hardware h;
  h.vus = c.vus;
  const auto add = [&](const std::string& name, int clb, int io) {
    const DeviceArea& a = area.at(name);
    const DeviceArea cap = part_capacity(a.part);
    Hardware::Device d{name, a.part, clb, io, cap.clb, cap.io};
    if (cap.clb && (clb > cap.clb || io > cap.io)) {
      h.fits = false;
      h.notes.push_back(name + " needs " + std::to_string(clb) + " CLBs / " + std::to_string(io) + " pins, its " +
                        a.part + " has " + std::to_string(cap.clb) + " / " + std::to_string(cap.io));
    }
    h.devices.push_back(d);
    h.clbs += clb;
  };
  add("pci", area.at("pci").clb, area.at("pci").io);
  int cache_clb = area.at("cache").clb;
  if (c.cache == "none") {
    h.notes.push_back("no cache: the cache device is charged as the area flow's (it still carries the memory path)");
  } else {
    if (c.lines != kCacheLines) {
      cache_clb += int(std::ceil(double(c.lines - kCacheLines) * kTagBits / kRam32BitsPerClb));
      h.notes.push_back("cache of " + std::to_string(c.lines) + " lines: the area flow's " +
                        std::to_string(kCacheLines) + "-line device with its tag RAM scaled (estimate)");
    }
    if (c.cache != "manhattan")
      h.notes.push_back("cache organisation " + c.cache + ": not synthesised, charged as the Manhattan device");
    h.sram_bits = uint64_t(c.lines) * kCacheBlockElements * 32;
  }
  add("cache", cache_clb, area.at("cache").io);
  for (int v = 0; v < c.vus; ++v) {
    const std::string name = "vu" + std::to_string(v);
    const DeviceArea& a = area.count(name) ? area.at(name) : area.at("vu0");
    if (!area.count(name)) throw Error("area: no device \"" + name + "\" for " + std::to_string(c.vus) + " VUs");
    add(name, a.clb, a.io);
  }
  const int b = c.offset_bits ? c.offset_bits : kOffsetBits, w = c.weight_bits ? c.weight_bits : 8;
  h.prom_bits = (uint64_t(1) << (3 * b + 8)) * uint64_t(w);
  return h;
}

}  // namespace rbcvr
