#include <algorithm>
#include <cstdlib>

#include "vu_types.hpp"

namespace rbcvr {

void skip_table(int32_t dx, int32_t dy, int32_t dz, uint16_t m[kSkipCodes]) {
  const int64_t dmax = std::max({std::llabs(dx), std::llabs(dy), std::llabs(dz), 1ll});
  m[0] = 1;
  for (int s = 1; s < kSkipCodes; ++s) {
    const int64_t v = int64_t(s) * kOne / dmax;
    m[s] = uint16_t(std::clamp<int64_t>(v, 1, kMaxRaypoints));
  }
}

}  // namespace rbcvr
