// NIfTI-1 (.nii, .nii.gz) volumes. Reading is done here, not by libnifti,
// because libnifti zero-fills missing voxels and ignores gzip CRC errors: a
// volume is read only if its header is consistent and every byte the header
// promises is present (gzip stream end and CRC included). Writing uses libnifti.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "host_sw/formats/volume.hpp"

namespace rbcvr {

// The resource budget for one input volume, checked from its header before
// any allocation. The CLI's --max-voxels raises it.
struct InputLimits {
  static constexpr uint64_t kDefaultMaxVoxels = uint64_t(1) << 27;  // 512^3: 512 MiB as float
  uint64_t max_voxels = kDefaultMaxVoxels;
  // Bytes of one (decompressed) file: the voxels at 4 bytes each plus room for header extensions.
  uint64_t max_bytes() const { return max_voxels * 4 + (uint64_t(64) << 20); }
};

// Where the source volume sits in the scanner's space, kept so that exported
// volumes overlay it in a NIfTI viewer.
struct NiftiGeometry {
  bool present = false;
  int16_t qform_code = 0, sform_code = 0;
  float quatern[3] = {0, 0, 0}, qoffset[3] = {0, 0, 0}, qfac = 1;
  float srow[3][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
  uint8_t xyzt_units = 0;
};

// A volume as stored: voxel values converted to float, plus what the file said.
struct RawVolume {
  int nx = 0, ny = 0, nz = 0;
  float dx = 1, dy = 1, dz = 1;  // voxel spacing (pixdim; 1 where it is not a positive finite number)
  float pixdim[3] = {1, 1, 1};   // pixdim[1..3] as stored, for the checks of voxel_spacing_mm
  std::string datatype;          // "uint8", "int16", "uint16", "float32"
  std::vector<float> data;       // x fastest, scl_slope/scl_inter applied
  NiftiGeometry geometry;
};

// Reads a 3D volume (a 4D file must have a single volume). Accepts uint8,
// int16, uint16 and float32 voxels; anything else is refused naming its type.
// Axes over 256 are refused unless allow_large (the caller will resample).
RawVolume read_nifti(const std::string& path, bool allow_large = false, const InputLimits& limits = {});
// The same from the bytes of a file (gzip-compressed or not); `what` names it in errors.
RawVolume parse_nifti(const std::vector<uint8_t>& file_bytes, const std::string& what, bool allow_large = false,
                      const InputLimits& limits = {});

// Reads a volume whose voxels must be integers 0..255 (e.g. a shaded volume or
// material tags as written by write_nifti_u8).
Volume8 read_nifti_u8(const std::string& path, const InputLimits& limits = {},
                      NiftiGeometry* geometry = nullptr);

// The voxel spacing of `raw` in millimetres (pixdim[1..3] scaled by the spatial
// unit of xyzt_units: metre, micron, or mm; unknown is taken as mm). NIfTI-1
// requires pixdim[i] positive; a spacing that is not a positive finite number,
// over kMaxSpacingMm, or whose largest / smallest ratio is over kMaxSpacingRatio
// is refused naming `what`, the field and its value.
inline constexpr double kMaxSpacingMm = 100;
inline constexpr double kMaxSpacingRatio = 64;
std::array<double, 3> voxel_spacing_mm(const RawVolume& raw, const std::string& what);

// Writes a uint8 volume (atomically: no partial file on failure). With a
// geometry, its qform/sform and units are kept (spacing is dx, dy, dz).
void write_nifti_u8(const std::string& path, const Volume8& v, float dx = 1, float dy = 1, float dz = 1,
                    const NiftiGeometry* geometry = nullptr);

}  // namespace rbcvr
