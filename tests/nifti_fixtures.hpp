// Writing small NIfTI files of any voxel type for the error-path tests of the
// preprocessing suites (rbcvr itself only writes uint8).
#pragma once
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nifti1_io.h>

namespace rbcvr::test {

// Writes `bytes` (nx*ny*nz voxels of NIfTI `datatype`, x fastest) to `path`.
inline void write_nifti_raw(const std::string& path, int nx, int ny, int nz, int datatype,
                            std::vector<unsigned char> bytes) {
  int dims[8] = {3, nx, ny, nz, 1, 1, 1, 1};
  nifti_image* im = nifti_make_new_nim(dims, datatype, 0);
  if (!im) throw std::runtime_error("nifti_make_new_nim failed");
  im->data = bytes.data();
  nifti_set_filenames(im, path.c_str(), 0, 1);
  nifti_image_write(im);
  im->data = nullptr;
  nifti_image_free(im);
}

template <class T>
void write_nifti_values(const std::string& path, int nx, int ny, int nz, int datatype, const std::vector<T>& v) {
  std::vector<unsigned char> bytes(v.size() * sizeof(T));
  std::memcpy(bytes.data(), v.data(), bytes.size());
  write_nifti_raw(path, nx, ny, nz, datatype, std::move(bytes));
}

}  // namespace rbcvr::test
