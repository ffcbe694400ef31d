#include "sim/pci/pci_card_driver.hpp"

#include <stdexcept>

namespace rbcvr::pci {

namespace {
constexpr uint32_t kCounterMask = 0xFFF;  // the VU's statistics counters are 12 bits
constexpr int kIncFields = 5;             // m*dX, m*dY, m*dZ, m*dF, m
}  // namespace

RayBurst ray_burst(const RayParams& r, uint32_t tag, int rmax) {
  if (rmax < 0 || rmax >= card::kSkipEntries) throw std::invalid_argument("ray_burst: rmax 0..7");
  RayBurst b;
  b.first_word = card::ray_first_word(rmax);
  auto entry = [&](int s, int fields) {
    const uint32_t m = r.m[s];
    const uint32_t v[kIncFields] = {m * uint32_t(r.dX), m * uint32_t(r.dY), m * uint32_t(r.dZ), m * uint32_t(r.dF), m};
    for (int f = 0; f < fields; ++f) b.words.push_back(v[f]);
  };
  for (int s = rmax; s >= 1; --s) entry(s, kIncFields);
  entry(0, kIncFields - 1);  // m[0] = 1: the unit writes it itself
  b.words.push_back(tag);
  b.words.push_back(r.X);
  b.words.push_back(r.Y);
  b.words.push_back(r.Z);
  b.words.push_back((uint32_t(r.octant & 7u) << 28) | (uint32_t(r.N & 0xFFFu) << 16) | (r.F0 & 0xFFFFu));
  return b;
}

std::array<uint32_t, 5> frame_words(const FrameParams& f) {
  uint32_t props = 0;
  for (int t = 0; t < kMaterials; ++t) props |= uint32_t(f.materials[t] & 3u) << (2 * t);
  return {f.base, uint32_t(f.map.bx) | uint32_t(f.map.by) << 4 | uint32_t(f.map.bz) << 8, f.threshold,
          f.landing_run, props};
}

uint32_t mdrp_word(const FrameParams& f) {
  return uint32_t(f.mdrp[0] & 0x7Fu) | uint32_t(f.mdrp[1] & 0x7Fu) << 7 | uint32_t(f.mdrp[2] & 0x7Fu) << 14;
}

std::array<uint32_t, 8> result_words(const RayResult& r, uint32_t tag) {
  const RayCounters& c = r.count;
  return {tag,
          r.acc[0],
          r.acc[1],
          r.acc[2],
          r.acc[3],
          (c.discarded & kCounterMask) << 16 | uint32_t(r.landed & 1u) << 8 | r.opaque,
          (c.empty & kCounterMask) << 16 | (c.visited & kCounterMask),
          (c.full & kCounterMask) << 16 | (c.below & kCounterMask)};
}

RayResult result_from_words(const uint32_t w[8]) {
  RayResult r;
  r.id = w[0];
  for (int t = 0; t < 4; ++t) r.acc[t] = w[1 + t];
  r.opaque = uint8_t(w[5] & 0xFFu);
  r.landed = uint8_t(w[5] >> 8 & 1u);
  r.count.discarded = w[5] >> 16 & kCounterMask;
  r.count.visited = w[6] & kCounterMask;
  r.count.empty = w[6] >> 16 & kCounterMask;
  r.count.below = w[7] & kCounterMask;
  r.count.full = w[7] >> 16 & kCounterMask;
  return r;
}

uint32_t CardDriver::config_read(int reg) {
  HostCpu::Txn t;
  t.kind = HostCpu::Kind::kConfigRead;
  t.addr = config_address(device_, 0, reg);
  const size_t id = cpu_.submit(std::move(t));
  wait_(id);
  return cpu_.txn(id).data[0];
}

void CardDriver::config_write(int reg, uint32_t value, uint8_t be_n) {
  HostCpu::Txn t;
  t.kind = HostCpu::Kind::kConfigWrite;
  t.addr = config_address(device_, 0, reg);
  t.data = {value};
  t.be_n = be_n;
  wait_(cpu_.submit(std::move(t)));
}

uint32_t CardDriver::read32(uint32_t bar_offset) {
  HostCpu::Txn t;
  t.kind = HostCpu::Kind::kMemRead;
  t.addr = bar_ + bar_offset;
  t.count = 1;
  const size_t id = cpu_.submit(std::move(t));
  wait_(id);
  return cpu_.txn(id).data[0];
}

void CardDriver::write32(uint32_t bar_offset, uint32_t value) { wait_(write_burst(bar_offset, {value})); }

size_t CardDriver::write_burst(uint32_t bar_offset, std::vector<uint32_t> words) {
  HostCpu::Txn t;
  t.kind = HostCpu::Kind::kMemWrite;
  t.addr = bar_ + bar_offset;
  t.data = std::move(words);
  return cpu_.submit(std::move(t));
}

CardDriver::Enumeration CardDriver::enumerate(uint32_t bar_base, uint8_t latency_timer) {
  Enumeration e;
  const uint32_t id = config_read(card::kCfgId);
  e.vendor = uint16_t(id & 0xFFFFu);
  e.device = uint16_t(id >> 16);
  e.found = e.vendor != 0xFFFFu;
  if (!e.found) return e;
  e.class_revision = config_read(card::kCfgClass);
  e.interrupt_pin = uint8_t(config_read(card::kCfgInterrupt) >> 8);
  config_write(card::kCfgBar0, 0xFFFFFFFFu);
  const uint32_t sized = config_read(card::kCfgBar0) & ~0xFu;  // bits 3:0 describe the BAR
  e.bar_size = ~sized + 1u;
  config_write(card::kCfgBar0, bar_base);
  e.bar = config_read(card::kCfgBar0) & ~0xFu;
  // Latency timer: byte 1 of register 3 only.
  config_write(card::kCfgMisc, uint32_t(latency_timer) << 8, uint8_t(~0x2u & 0xFu));
  config_write(card::kCfgCommand, card::kCmdMemory | card::kCmdBusMaster | card::kCmdParityResponse, 0xC);
  bar_ = e.bar;
  return e;
}

size_t CardDriver::set_interrupt_mask(uint32_t mask) {
  return write_burst(card::offset(card::kControl, card::kWordIntMask), {mask});
}

size_t CardDriver::send_frame(const FrameParams& f) {
  const std::array<uint32_t, 5> w = frame_words(f);
  write_burst(card::offset(card::kControl, card::kWordMdrp), {mdrp_word(f)});
  return write_burst(card::offset(card::kBroadcast, 0), std::vector<uint32_t>(w.begin(), w.end()));
}

size_t CardDriver::send_ray(int vu, const RayParams& r, uint32_t tag, int rmax) {
  RayBurst b = ray_burst(r, tag, rmax);
  return write_burst(card::offset(card::ray(vu), b.first_word), std::move(b.words));
}

size_t CardDriver::read_result(int vu, uint32_t first_word) {
  if (first_word >= card::kResultWords) throw std::invalid_argument("read_result: word 0..7");
  HostCpu::Txn t;
  t.kind = HostCpu::Kind::kMemRead;
  t.addr = bar_ + card::offset(card::result(vu), first_word);
  t.count = card::kResultWords - first_word;
  return cpu_.submit(std::move(t));
}

RayResult CardDriver::result(size_t txn) const {
  const HostCpu::Txn& t = cpu_.txn(txn);
  uint32_t w[8] = {};
  const size_t first = card::kResultWords - t.count;
  for (size_t i = 0; i < t.count; ++i) w[first + i] = t.data[i];
  return result_from_words(w);
}

}  // namespace rbcvr::pci
