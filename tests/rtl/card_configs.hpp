// The card configurations the whole-card suites run, by number: 1 and 2 the
// board (docs/board.md) with one and two VUs, the card that fits its parts;
// 3 the k+1 study card with two VUs and the hit-under-miss controller, so the
// study variant stays proven too; 4 the board with two VUs and the fill
// queue in its cache device (16-bit tags: an MDRP write sweeps the cache).
#pragma once
#include "sim/rtl/rtl_system.hpp"

namespace rbcvr::test {

inline constexpr int kCardConfigs[] = {1, 2, 3, 4};

// `base` with the card, the VUs and the controller of configuration `config`.
inline sim::RtlSystemOptions card_options(int config, sim::RtlSystemOptions base = {}) {
  base.card = config == 3 ? sim::RtlCard::kK1 : sim::RtlCard::kBoard;
  base.vus = config == 1 ? 1 : 2;
  base.hit_under_miss = config == 3;
  base.fill_queue = config == 4;
  return base;
}

inline const char* card_config_name(int config) {
  return config == 1 ? "board_1vu" : config == 2 ? "board_2vu" : config == 3 ? "k1_2vu_hum" : "board_2vu_fillq";
}

}  // namespace rbcvr::test
