#include "host_sw/formats/nifti_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sys/stat.h>

#include <nifti1_io.h>
#include <zlib.h>

#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/rbc_format.hpp"

namespace rbcvr {

namespace {

constexpr size_t kHeaderBytes = 348;  // sizeof_hdr of NIfTI-1
constexpr size_t kChunk = size_t(1) << 20;

struct ImageDeleter {
  void operator()(nifti_image* im) const { nifti_image_free(im); }
};
using ImagePtr = std::unique_ptr<nifti_image, ImageDeleter>;

// ---- the bytes of the file, decompressed -------------------------------------

// A gzip stream inflated in pieces, so the header can be checked (budget,
// consistency) before the voxels are allocated, and memory grows only with
// data that is really there.
class Inflater {
 public:
  Inflater(const std::vector<uint8_t>& in, const std::string& what) : what_(what) {
    std::memset(&z_, 0, sizeof z_);
    if (inflateInit2(&z_, 16 + MAX_WBITS) != Z_OK) throw Error(what + ": cannot start gzip decompression");
    z_.next_in = const_cast<Bytef*>(in.data());
    z_.avail_in = uInt(in.size());  // read_nifti bounds the file size far below 4 GiB... see below
    if (in.size() > UINT32_MAX) {
      inflateEnd(&z_);
      throw Error(what + ": compressed file over 4 GiB");
    }
  }
  ~Inflater() { inflateEnd(&z_); }
  bool finished() const { return finished_; }
  size_t trailing_input() const { return z_.avail_in; }

  // Appends up to n bytes to out; returns how many came.
  size_t pull(std::vector<uint8_t>& out, size_t n) {
    const size_t old = out.size();
    out.resize(old + n);
    size_t got = 0;
    while (got < n && !finished_) {
      z_.next_out = out.data() + old + got;
      z_.avail_out = uInt(n - got);
      const int r = inflate(&z_, Z_NO_FLUSH);
      got = n - z_.avail_out;
      if (r == Z_STREAM_END) {
        finished_ = true;
      } else if (r == Z_BUF_ERROR || (r == Z_OK && z_.avail_in == 0 && z_.avail_out > 0)) {
        throw Error(what_ + ": truncated: the gzip stream ends early (after " + std::to_string(z_.total_out) +
                    " bytes)");
      } else if (r != Z_OK) {
        throw Error(what_ + ": corrupt gzip data (" + (z_.msg ? z_.msg : "error " + std::to_string(r)) +
                    "); gzip -t tells more");
      }
    }
    out.resize(old + got);
    return got;
  }

 private:
  z_stream z_;
  std::string what_;
  bool finished_ = false;
};

// ---- the header -----------------------------------------------------------------

struct Header {
  bool swap = false;
  int16_t dim[8] = {};
  int16_t datatype = 0, bitpix = 0;
  float pixdim[8] = {};
  double vox_offset = 0;
  float slope = 0, inter = 0;
  NiftiGeometry geometry;
};

uint32_t rd32(const uint8_t* p, bool swap) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return swap ? __builtin_bswap32(v) : v;
}
int16_t rd16(const uint8_t* p, bool swap) {
  uint16_t v;
  std::memcpy(&v, p, 2);
  return int16_t(swap ? __builtin_bswap16(v) : v);
}
float rdf(const uint8_t* p, bool swap) {
  const uint32_t u = rd32(p, swap);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// libnifti's spelling of a type code ("FLOAT64"), as the messages have always said.
std::string type_name(int dt) { return nifti_datatype_string(dt); }

int supported_bytes(int dt) {
  switch (dt) {
    case DT_UINT8: return 1;
    case DT_INT16: case DT_UINT16: return 2;
    case DT_FLOAT32: return 4;
    default: return 0;
  }
}

Header parse_header(const uint8_t* h, size_t n, const std::string& what) {
  if (n < kHeaderBytes)
    throw Error(what + ": not a readable NIfTI-1 file (" + std::to_string(n) +
                " bytes, shorter than its 348-byte header)");
  Header hd;
  const uint32_t size_le = rd32(h, false);
  if (size_le != kHeaderBytes) {
    if (rd32(h, true) != kHeaderBytes)
      throw Error(what + ": not a readable NIfTI-1 file (sizeof_hdr " + std::to_string(int32_t(size_le)) + ", expected 348)");
    hd.swap = true;
  }
  const bool s = hd.swap;
  if (std::memcmp(h + 344, "n+1\0", 4) != 0) {
    if (std::memcmp(h + 344, "ni1\0", 4) == 0)
      throw Error(what + ": magic 'ni1' is a .hdr/.img pair; only single-file .nii/.nii.gz is supported");
    throw Error(what + ": not a readable NIfTI-1 file (magic is not 'n+1'; Analyze 7.5 files are not supported)");
  }
  for (int i = 0; i < 8; ++i) hd.dim[i] = rd16(h + 40 + 2 * i, s);
  hd.datatype = rd16(h + 70, s);
  hd.bitpix = rd16(h + 72, s);
  for (int i = 0; i < 8; ++i) hd.pixdim[i] = rdf(h + 76 + 4 * i, s);
  hd.vox_offset = rdf(h + 108, s);
  hd.slope = rdf(h + 112, s);
  hd.inter = rdf(h + 116, s);
  NiftiGeometry& g = hd.geometry;
  g.present = true;
  g.xyzt_units = h[123];
  g.qform_code = rd16(h + 252, s);
  g.sform_code = rd16(h + 254, s);
  for (int i = 0; i < 3; ++i) {
    g.quatern[i] = rdf(h + 256 + 4 * i, s);
    g.qoffset[i] = rdf(h + 268 + 4 * i, s);
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) g.srow[r][c] = rdf(h + 280 + 16 * r + 4 * c, s);
  g.qfac = hd.pixdim[0] < 0 ? -1.0f : 1.0f;

  const int ndim = hd.dim[0];
  if (ndim < 1 || ndim > 7) throw Error(what + ": dim[0] " + std::to_string(ndim) + " is outside 1..7");
  for (int i = 1; i <= ndim; ++i)
    if (hd.dim[i] < 1)
      throw Error(what + ": dim[" + std::to_string(i) + "] " + std::to_string(hd.dim[i]) + " is not positive");
  for (int i = 4; i <= ndim; ++i)
    if (hd.dim[i] > 1)
      throw Error(what + ": has " + std::to_string(ndim) + " dimensions with more than one volume (dim[" +
                  std::to_string(i) + "] " + std::to_string(hd.dim[i]) + "); a 3D volume is required");
  const int bytes = supported_bytes(hd.datatype);
  if (!bytes) {
    throw Error(what + ": unsupported voxel type '" + type_name(hd.datatype) + "' (code " +
                std::to_string(hd.datatype) + "; supported: uint8, int16, uint16, float32)");
  }
  if (hd.bitpix != 8 * bytes)
    throw Error(what + ": bitpix " + std::to_string(hd.bitpix) + " does not match datatype " +
                type_name(hd.datatype) + " (" + std::to_string(8 * bytes) + " bits)");
  if (!(hd.vox_offset >= double(kHeaderBytes)) || hd.vox_offset != std::floor(hd.vox_offset) ||
      hd.vox_offset > 1e15)
    throw Error(what + ": vox_offset " + std::to_string(hd.vox_offset) + " is not a whole byte offset >= 348");
  return hd;
}

template <class T>
void convert(const uint8_t* src, size_t n, bool swap, float slope, float inter, std::vector<float>& out) {
  out.resize(n);
  for (size_t i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, src + i * sizeof(T), sizeof(T));
    if (swap) {
      if constexpr (sizeof(T) == 2) {
        uint16_t u;
        std::memcpy(&u, &v, 2);
        u = __builtin_bswap16(u);
        std::memcpy(&v, &u, 2);
      } else if constexpr (sizeof(T) == 4) {
        uint32_t u;
        std::memcpy(&u, &v, 4);
        u = __builtin_bswap32(u);
        std::memcpy(&v, &u, 4);
      }
    }
    out[i] = float(v) * slope + inter;
  }
}

float spacing(float f) { return std::isfinite(f) && f > 0 ? f : 1.0f; }

}  // namespace

RawVolume parse_nifti(const std::vector<uint8_t>& file, const std::string& what, bool allow_large,
                      const InputLimits& limits) {
  const bool gz = file.size() >= 2 && file[0] == 0x1f && file[1] == 0x8b;
  std::unique_ptr<Inflater> inflater;
  std::vector<uint8_t> inflated;
  const uint8_t* bytes = file.data();
  size_t have = file.size();
  if (gz) {
    inflater = std::make_unique<Inflater>(file, what);
    inflater->pull(inflated, kHeaderBytes);
    bytes = inflated.data();
    have = inflated.size();
  }
  const Header hd = parse_header(bytes, have, what);

  RawVolume v;
  v.nx = hd.dim[1];
  v.ny = hd.dim[0] >= 2 ? hd.dim[2] : 1;
  v.nz = hd.dim[0] >= 3 ? hd.dim[3] : 1;
  v.dx = spacing(hd.pixdim[1]);
  v.dy = spacing(hd.pixdim[2]);
  v.dz = spacing(hd.pixdim[3]);
  for (int i = 0; i < 3; ++i) v.pixdim[i] = hd.pixdim[i + 1];
  // A 1D or 2D file has no width along its missing axes: one voxel of 1 there.
  for (int i = std::max<int>(hd.dim[0], 0); i < 3; ++i) v.pixdim[i] = 1;
  v.geometry = hd.geometry;
  if (allow_large) {
    const int dims[3] = {v.nx, v.ny, v.nz};
    for (int i = 0; i < 3; ++i)
      if (dims[i] < kMinAxis)
        throw Error(what + ": " + "xyz"[i] + std::string(" dimension ") + std::to_string(dims[i]) + " is below the minimum of 3");
  } else {
    check_dimensions(v.nx, v.ny, v.nz, what.c_str());
  }
  const uint64_t n = uint64_t(v.nx) * uint64_t(v.ny) * uint64_t(v.nz);
  const std::string dims = std::to_string(v.nx) + "x" + std::to_string(v.ny) + "x" + std::to_string(v.nz);
  if (n > limits.max_voxels)
    throw Error(what + ": header claims " + dims + " = " + std::to_string(n) + " voxels, over the input budget of " +
                std::to_string(limits.max_voxels) + " (raise it with --max-voxels)");
  const int bpp = supported_bytes(hd.datatype);
  const uint64_t offset = uint64_t(hd.vox_offset);
  const uint64_t need = offset + n * uint64_t(bpp);
  if (need > limits.max_bytes())
    throw Error(what + ": header needs " + std::to_string(need) + " bytes, over the input budget of " +
                std::to_string(limits.max_bytes()) + " (raise it with --max-voxels)");

  if (gz) {
    while (inflated.size() < need && !inflater->finished())
      inflater->pull(inflated, size_t(std::min<uint64_t>(kChunk, need - inflated.size())));
    // Read to the stream's end, so the CRC and length are checked, without keeping the rest.
    std::vector<uint8_t> scratch;
    uint64_t extra = 0;
    while (!inflater->finished()) {
      scratch.clear();
      extra += inflater->pull(scratch, 1 << 16);
      if (inflated.size() + extra > limits.max_bytes())
        throw Error(what + ": decompresses to more than the input budget of " + std::to_string(limits.max_bytes()) +
                    " bytes");
    }
    if (inflater->trailing_input())
      throw Error(what + ": " + std::to_string(inflater->trailing_input()) +
                  " bytes of trailing data after the gzip stream");
    bytes = inflated.data();
    have = inflated.size();
  }
  if (have < need)
    throw Error(what + ": truncated: " + std::to_string(have) + " bytes, the header needs " + std::to_string(need) +
                " (vox_offset " + std::to_string(offset) + " + " + dims + " voxels of " + std::to_string(bpp) +
                " bytes)");

  float slope = hd.slope, inter = hd.inter;
  if (slope == 0 || !std::isfinite(slope)) { slope = 1; inter = 0; }
  if (!std::isfinite(inter)) inter = 0;
  const uint8_t* src = bytes + offset;
  switch (hd.datatype) {
    case DT_UINT8: v.datatype = "uint8"; convert<uint8_t>(src, n, hd.swap, slope, inter, v.data); break;
    case DT_INT16: v.datatype = "int16"; convert<int16_t>(src, n, hd.swap, slope, inter, v.data); break;
    case DT_UINT16: v.datatype = "uint16"; convert<uint16_t>(src, n, hd.swap, slope, inter, v.data); break;
    default: v.datatype = "float32"; convert<float>(src, n, hd.swap, slope, inter, v.data); break;
  }
  for (float& f : v.data)
    if (!std::isfinite(f)) f = 0;  // NaN voxels are background
  return v;
}

RawVolume read_nifti(const std::string& path, bool allow_large, const InputLimits& limits) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw Error(path + ": no such file");
  if (S_ISREG(st.st_mode) && uint64_t(st.st_size) > limits.max_bytes())
    throw Error(path + ": file is " + std::to_string(st.st_size) + " bytes, over the input budget of " +
                std::to_string(limits.max_bytes()) + " (raise it with --max-voxels)");
  return parse_nifti(read_file(path), path, allow_large, limits);
}

Volume8 read_nifti_u8(const std::string& path, const InputLimits& limits, NiftiGeometry* geometry) {
  const RawVolume raw = read_nifti(path, false, limits);
  if (geometry) *geometry = raw.geometry;
  Volume8 v(raw.nx, raw.ny, raw.nz);
  for (size_t i = 0; i < raw.data.size(); ++i) {
    const float f = raw.data[i];
    if (f < 0 || f > 255 || f != std::floor(f))
      throw Error(path + ": voxel " + std::to_string(i) + " value " + std::to_string(f) +
                  " is not an integer in 0..255");
    v.data[i] = uint8_t(f);
  }
  return v;
}

std::array<double, 3> voxel_spacing_mm(const RawVolume& raw, const std::string& what) {
  const int unit = raw.geometry.xyzt_units & 0x07;  // XYZT_TO_SPACE
  double scale = 1;
  const char* unit_name = "mm";
  if (unit == NIFTI_UNITS_METER) { scale = 1000; unit_name = "m"; }
  else if (unit == NIFTI_UNITS_MICRON) { scale = 0.001; unit_name = "um"; }
  const std::string hint = " (render the grid as cubic voxels with --ignore-spacing)";
  std::array<double, 3> mm{};
  for (int i = 0; i < 3; ++i) {
    const float p = raw.pixdim[i];
    const std::string field = "pixdim[" + std::to_string(i + 1) + "] " + std::to_string(p);
    if (!std::isfinite(p) || p <= 0)
      throw Error(what + ": " + field + " is not a positive voxel width (NIfTI-1 requires pixdim[1..3] > 0)" + hint);
    mm[size_t(i)] = double(p) * scale;
    if (mm[size_t(i)] > kMaxSpacingMm)
      throw Error(what + ": " + field + " " + unit_name + " is a voxel wider than " +
                  std::to_string(int(kMaxSpacingMm)) + " mm (xyzt_units " + std::to_string(raw.geometry.xyzt_units) +
                  ")" + hint);
  }
  const double lo = std::min({mm[0], mm[1], mm[2]}), hi = std::max({mm[0], mm[1], mm[2]});
  if (hi / lo > kMaxSpacingRatio) {
    char buf[160];
    std::snprintf(buf, sizeof buf, ": pixdim[1..3] %g x %g x %g: the ratio of the largest to the smallest voxel width"
                  " is %g, over %g", double(raw.pixdim[0]), double(raw.pixdim[1]), double(raw.pixdim[2]), hi / lo,
                  kMaxSpacingRatio);
    throw Error(what + buf + hint);
  }
  return mm;
}

void write_nifti_u8(const std::string& path, const Volume8& v, float dx, float dy, float dz,
                    const NiftiGeometry* geometry) {
  std::string ext = ".nii";
  if (path.size() >= 7 && path.compare(path.size() - 7, 7, ".nii.gz") == 0) ext = ".nii.gz";
  else if (path.size() < 4 || path.compare(path.size() - 4, 4, ".nii") != 0)
    throw Error(path + ": output must end in .nii or .nii.gz");
  write_via_temp(path, [&](const std::string& tmp) {
    int dims[8] = {3, v.nx, v.ny, v.nz, 1, 1, 1, 1};
    ImagePtr im(nifti_make_new_nim(dims, DT_UINT8, 0));
    if (!im) throw Error(path + ": cannot create NIfTI header");
    im->dx = im->pixdim[1] = dx;
    im->dy = im->pixdim[2] = dy;
    im->dz = im->pixdim[3] = dz;
    if (geometry && geometry->present) {
      const NiftiGeometry& g = *geometry;
      im->qform_code = g.qform_code;
      im->sform_code = g.sform_code;
      im->quatern_b = g.quatern[0];
      im->quatern_c = g.quatern[1];
      im->quatern_d = g.quatern[2];
      im->qoffset_x = g.qoffset[0];
      im->qoffset_y = g.qoffset[1];
      im->qoffset_z = g.qoffset[2];
      im->qfac = im->pixdim[0] = g.qfac;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) im->sto_xyz.m[r][c] = g.srow[r][c];
      im->sto_xyz.m[3][0] = im->sto_xyz.m[3][1] = im->sto_xyz.m[3][2] = 0;
      im->sto_xyz.m[3][3] = 1;
      im->xyz_units = XYZT_TO_SPACE(g.xyzt_units);
      im->time_units = XYZT_TO_TIME(g.xyzt_units);
    }
    im->data = const_cast<uint8_t*>(v.data.data());
    if (nifti_set_filenames(im.get(), tmp.c_str(), 0, 1) != 0) {
      im->data = nullptr;
      throw Error(path + ": cannot set output name");
    }
    nifti_image_write(im.get());
    im->data = nullptr;  // not ours to free
    struct stat st {};
    if (::stat(tmp.c_str(), &st) != 0) throw Error(path + ": write failed");
  }, ext);
}

}  // namespace rbcvr
