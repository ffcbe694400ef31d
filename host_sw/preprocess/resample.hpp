// Resampling to the accelerator's cubic grid (docs/preprocessing.md,
// "Voxel spacing" and "Resampling"): anisotropic voxels made isotropic, and
// volumes with an axis over 256 voxels downsampled (--resample). One
// common factor f = max(n)/256 keeps the aspect ratio; each axis gets
// floor(n/f) voxels (the largest exactly 256), and an output voxel is the
// exact box-filter average of the input voxels its interval covers.
#pragma once
#include <array>
#include <vector>

#include "host_sw/formats/nifti_io.hpp"

namespace rbcvr {

// Output dimensions for `dims`, each <= max_axis (unchanged if all fit).
std::array<int, 3> fitted_dims(const std::array<int, 3>& dims, int max_axis);

// Spacings within this relative difference count as isotropic (pixdim written
// as 0.9375 and 0.93750006 is one scanner's one spacing), and are left alone.
inline constexpr double kIsotropicTolerance = 1e-3;

// The grid that makes the voxels of `dims` at `spacing_mm` cubic: every axis
// at the smallest spacing, round(n * spacing / smallest) voxels (so thick
// slices are interpolated, never thin ones averaged away). `dims` itself when
// the spacing is isotropic. Axes may come out over 256 (the caller decides).
std::array<int, 3> isotropic_dims(const std::array<int, 3>& dims, const std::array<double, 3>& spacing_mm);

// Each axis to its size in `out_dims`, separably: an axis that shrinks by the
// area-weighted box filter, one that grows by linear interpolation (both
// cell-centred), one that keeps its size untouched. Spacing is scaled by
// n_in/n_out per axis.
RawVolume resample_volume(const RawVolume& in, const std::array<int, 3>& out_dims, int threads = 0);
// The downsampling of --resample (every axis shrinks or stays).
inline RawVolume box_resample(const RawVolume& in, const std::array<int, 3>& out_dims, int threads = 0) {
  return resample_volume(in, out_dims, threads);
}

// Labels (integers) are not averaged: each output voxel takes the input voxel
// under its centre, floor((i + 0.5) * n_in / n_out).
std::vector<float> nearest_resample(const std::vector<float>& in, const std::array<int, 3>& in_dims,
                                    const std::array<int, 3>& out_dims);

}  // namespace rbcvr
