// Encoders that fill the same 32-bit code element as the paper's BTC (docs/design.md
// section 4: Cu, Dc, 12 decision bits, tag), so the unchanged VU and weight
// PROM decode them: only the host's choice of the two levels and of which
// voxels take the upper one differs. The study (docs/REPORT.md) judges them on rendered frames.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "host_sw/preprocess/btc.hpp"

namespace rbcvr {

enum class EncoderKind {
  kBtc,        // the paper's moment-preserving BTC (btc_encode), the default
  kMse,        // the two-level split and levels of least squared voxel error
  kThreshold,  // blocks straddling the render threshold split at it; levels = group means
  kInterp,     // the least-squares split, levels fitted to the trilinear samples inside the cells
  kInterpSearch,  // interp over every split of the sorted values: the one whose samples are closest
};

// "btc", "mse", "threshold", "interp", "interp-search"; throws rbcvr::Error naming the bad name.
EncoderKind parse_encoder(const std::string& name);
std::string encoder_name(EncoderKind kind);
std::vector<std::string> encoder_names();  // every kind, in enum order

// One 12-voxel block (v[p], p = 4*dx + 2*dz + dy) by `kind`. `threshold` is
// the frame threshold T kThreshold splits at (the others ignore it). The
// result always satisfies 1 <= Cu, Dc <= Cu for a block with a non-zero voxel.
BtcCode encode_block(EncoderKind kind, const uint8_t v[kBlockVoxels], int threshold);

// Squared error of the decoded voxels against v (for tests and the report).
int64_t block_sse(const BtcCode& c, const uint8_t v[kBlockVoxels]);

// Squared error of the trilinear samples inside the element's two cells (4
// a unit along each axis) of the decoded block against those of v: what
// interp and interp-search minimise.
double interp_sample_error(const BtcCode& c, const uint8_t v[kBlockVoxels]);

}  // namespace rbcvr
