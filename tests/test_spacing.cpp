// Voxel spacing (docs/preprocessing.md, "Voxel spacing"): NIfTI pixdim is
// honoured by resampling anisotropic voxels to cubic ones before windowing,
// so the VU, the RBC format and every model see the same cubic grid. An
// isotropic volume is untouched (the same bytes with and without
// --ignore-spacing), an anisotropic sphere renders round, bad pixdim is
// refused naming the file, field and value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/formats/image_io.hpp"
#include "host_sw/formats/nifti_io.hpp"
#include "host_sw/preprocess/preprocess.hpp"
#include "host_sw/preprocess/resample.hpp"
#include "tests/support.hpp"

using namespace rbcvr;
namespace fs = std::filesystem;

namespace {

const std::string kCli = RBCVR_CLI;
int cli(const std::string& args, std::string* log = nullptr) { return test::run_command(kCli + " " + args, log); }

// A ball of radius `r_mm` about the centre of the physical box, sampled on an
// nx x ny x nz grid of voxels dx x dy x dz mm (cell-centred: voxel i of an axis
// at (i + 0.5) * d); value 200 inside. Its edge is a one-millimetre ramp, or
// with edge_sigma_mm > 0 a smooth (Gaussian-blurred) step of that sigma.
Volume8 ball(int nx, int ny, int nz, double dx, double dy, double dz, double r_mm, double edge_sigma_mm = 0) {
  Volume8 v(nx, ny, nz);
  const double cx = nx * dx / 2, cy = ny * dy / 2, cz = nz * dz / 2;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const double px = (x + 0.5) * dx - cx, py = (y + 0.5) * dy - cy, pz = (z + 0.5) * dz - cz;
        const double d = std::sqrt(px * px + py * py + pz * pz);
        const double inside = edge_sigma_mm > 0 ? 0.5 * std::erfc((d - r_mm) / (std::sqrt(2.0) * edge_sigma_mm))
                                                : std::clamp(r_mm - d + 0.5, 0.0, 1.0);
        v.data[v.index(x, y, z)] = uint8_t(std::lround(200 * inside));
      }
  return v;
}

// An uncompressed .nii whose pixdim[1..3] and xyzt_units are then set byte by
// byte, so values libnifti would not write (0, negative, NaN) can be tested.
void write_with_pixdim(const std::string& path, const Volume8& v, float p1, float p2, float p3, int units = 2) {
  write_nifti_u8(path, v, 1, 1, 1);
  std::vector<uint8_t> b = read_file(path);
  const float p[3] = {p1, p2, p3};
  for (int i = 0; i < 3; ++i) std::memcpy(&b[size_t(80 + 4 * i)], &p[i], 4);  // pixdim[1..3] at 76 + 4 i
  b[123] = uint8_t(units);
  write_file_atomic(path, b);
}

RawVolume raw_with(float p1, float p2, float p3, int units = 2) {
  RawVolume r;
  r.pixdim[0] = p1;
  r.pixdim[1] = p2;
  r.pixdim[2] = p3;
  r.geometry.xyzt_units = uint8_t(units);
  return r;
}

// Bounding box of the non-zero pixels of a frame: {width, height}.
std::array<int, 2> silhouette(const Image8& im) {
  int x0 = im.width, x1 = -1, y0 = im.height, y1 = -1;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (im.data[size_t(y) * im.width + x]) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
  return {x1 - x0 + 1, y1 - y0 + 1};
}

}  // namespace

TEST(Spacing, PixdimInMillimetresByTheUnitsField) {
  EXPECT_EQ(voxel_spacing_mm(raw_with(1, 1, 2.5f), "f"), (std::array<double, 3>{1, 1, 2.5}));
  const auto m = voxel_spacing_mm(raw_with(0.001f, 0.001f, 0.002f, 1), "f");  // metres
  EXPECT_NEAR(m[0], 1, 1e-6);
  EXPECT_NEAR(m[2], 2, 1e-6);
  EXPECT_NEAR(voxel_spacing_mm(raw_with(500, 500, 500, 3), "f")[1], 0.5, 1e-9);  // microns
  EXPECT_EQ(voxel_spacing_mm(raw_with(0.7f, 0.7f, 0.7f, 0), "f")[0], double(0.7f));  // unknown: mm
}

TEST(Spacing, BadPixdimRefusedNamingFileFieldAndValue) {
  const float nan = std::nanf("");
  struct Case { RawVolume raw; std::string expect; };
  const Case cases[] = {
      {raw_with(1, 1, 0), "vol.nii: pixdim[3] 0.000000 is not a positive voxel width"},
      {raw_with(1, -1, 1), "vol.nii: pixdim[2] -1.000000 is not a positive voxel width"},
      {raw_with(nan, 1, 1), "vol.nii: pixdim[1] nan is not a positive voxel width"},
      {raw_with(1, 1, INFINITY), "vol.nii: pixdim[3] inf is not a positive"},
      {raw_with(1, 1, 150), "vol.nii: pixdim[3] 150.000000 mm is a voxel wider than 100 mm"},
      {raw_with(0.001f, 0.001f, 0.2f, 1), "vol.nii: pixdim[3] 0.200000 m is a voxel wider than 100 mm"},
      {raw_with(0.5f, 0.5f, 40), "ratio of the largest to the smallest voxel width is 80, over 64"},
  };
  for (const Case& c : cases) {
    const std::string msg = test::error_of([&] { voxel_spacing_mm(c.raw, "vol.nii"); });
    EXPECT_NE(msg.find(c.expect), std::string::npos) << msg;
    EXPECT_NE(msg.find("--ignore-spacing"), std::string::npos) << msg;
  }
}

TEST(Spacing, IsotropicDimsGrowTheThickAxesOnly) {
  EXPECT_EQ(isotropic_dims({64, 64, 26}, {1, 1, 2.5}), (std::array<int, 3>{64, 64, 65}));
  EXPECT_EQ(isotropic_dims({100, 80, 30}, {0.5, 1, 3}), (std::array<int, 3>{100, 160, 180}));
  EXPECT_EQ(isotropic_dims({181, 217, 181}, {1, 1, 1}), (std::array<int, 3>{181, 217, 181}));
  EXPECT_EQ(isotropic_dims({50, 50, 50}, {2, 2, 2}), (std::array<int, 3>{50, 50, 50}));
  // 0.9375 against 0.93750006: one spacing, not resampled.
  EXPECT_EQ(isotropic_dims({50, 50, 50}, {0.9375, 0.93750006, 0.9375}), (std::array<int, 3>{50, 50, 50}));
  EXPECT_EQ(isotropic_dims({50, 50, 50}, {1, 1, 1.01}), (std::array<int, 3>{50, 50, 51}));
}

TEST(Spacing, UpsamplingInterpolatesLinearlyAndLeavesOtherAxesExact) {
  RawVolume in;
  in.nx = 3;
  in.ny = 2;
  in.nz = 4;
  in.dz = 2;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) in.data.push_back(float(10 * z + 0.37 * x + 3.1 * y));
  const RawVolume out = resample_volume(in, {3, 2, 8});
  ASSERT_EQ(out.data.size(), size_t(3 * 2 * 8));
  EXPECT_FLOAT_EQ(out.dz, 1.0f);
  EXPECT_EQ(out.dx, 1.0f);
  for (int z = 0; z < 8; ++z) {
    // Output z sits at input (z + 0.5) / 2 - 0.5, clamped to the end voxels.
    const double u = std::clamp((z + 0.5) / 2 - 0.5, 0.0, 3.0);
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x)
        EXPECT_NEAR(out.data[(size_t(z) * 2 + y) * 3 + x], 10 * u + 0.37 * x + 3.1 * y, 1e-4) << x << y << z;
  }
  // An axis that keeps its size is copied: x and y here, bit for bit.
  const RawVolume same = resample_volume(in, {3, 2, 4});
  EXPECT_EQ(same.data, in.data);
}

// ch2 and the suite volumes are isotropic: the default must give today's bytes.
TEST(Spacing, IsotropicVolumeEncodesTheSameBytesWithAndWithoutIgnoreSpacing) {
  const std::string d = test::temp_dir("spacing_iso");
  write_with_pixdim(d + "/iso.nii", ball(40, 36, 30, 2, 2, 2, 25), 2, 2, 2);
  std::string log;
  ASSERT_EQ(cli("encode " + d + "/iso.nii -o " + d + "/a.rbc", &log), 0) << log;
  EXPECT_EQ(log.find("made isotropic"), std::string::npos) << log;
  ASSERT_EQ(cli("encode " + d + "/iso.nii --ignore-spacing -o " + d + "/b.rbc", &log), 0) << log;
  EXPECT_EQ(read_file(d + "/a.rbc"), read_file(d + "/b.rbc"));
  ASSERT_EQ(cli("render " + d + "/iso.nii --size 48 -o " + d + "/a.png", &log), 0) << log;
  ASSERT_EQ(cli("render " + d + "/iso.nii --size 48 --ignore-spacing -o " + d + "/b.png", &log), 0) << log;
  EXPECT_EQ(read_file(d + "/a.png"), read_file(d + "/b.png"));
  const std::string ch2 = test::ch2_path();
  if (ch2.empty()) GTEST_SKIP() << "ch2.nii.gz not installed (mricron)";
  ASSERT_EQ(cli("encode " + ch2 + " -o " + d + "/c.rbc", &log), 0) << log;
  ASSERT_EQ(cli("encode " + ch2 + " --ignore-spacing -o " + d + "/d.rbc", &log), 0) << log;
  EXPECT_EQ(read_file(d + "/c.rbc"), read_file(d + "/d.rbc"));
}

// The known answer: a ball scanned with 2.5 mm slices renders round. The
// default camera looks along -y with +z up: x across the frame, z up it.
struct BallFrames { std::array<int, 2> honoured, ignored; };
BallFrames render_ball(const std::string& d, double edge_sigma_mm) {
  write_with_pixdim(d + "/ball.nii", ball(64, 64, 26, 1, 1, 2.5, 24, edge_sigma_mm), 1, 1, 2.5f);
  std::string log;
  EXPECT_EQ(cli("encode " + d + "/ball.nii -o " + d + "/ball.rbc", &log), 0) << log;
  EXPECT_NE(log.find("spacing     1 x 1 x 2.5 mm made isotropic"), std::string::npos) << log;
  EXPECT_NE(log.find("dimensions  64x64x65"), std::string::npos) << log;
  EXPECT_EQ(cli("render " + d + "/ball.nii --size 128 --upscale 1 -o " + d + "/round.png", &log), 0) << log;
  EXPECT_EQ(cli("render " + d + "/ball.nii --size 128 --upscale 1 --ignore-spacing -o " + d + "/flat.png", &log), 0)
      << log;
  const BallFrames f{silhouette(read_png(d + "/round.png")), silhouette(read_png(d + "/flat.png"))};
  std::printf("edge sigma %g mm: silhouette honoured %d x %d px, ignored %d x %d px\n", edge_sigma_mm, f.honoured[0],
              f.honoured[1], f.ignored[0], f.ignored[1]);
  return f;
}

TEST(Spacing, AnisotropicBallRendersRoundUnlessSpacingIsIgnored) {
  // A band-limited edge (sigma 1.5 mm, as a scanner's point spread gives it):
  // the 2.5 mm slices sample it finely enough for the interpolation to restore it.
  const BallFrames f = render_ball(test::temp_dir("spacing_ball"), 1.5);
  EXPECT_GT(f.honoured[0], 60);
  EXPECT_LE(std::abs(f.honoured[0] - f.honoured[1]), 2) << f.honoured[0] << " x " << f.honoured[1];
  EXPECT_GT(double(f.ignored[0]) / f.ignored[1], 2.0) << f.ignored[0] << " x " << f.ignored[1];
}

TEST(Spacing, SharpEdgedBallIsRoundToTheSliceThickness) {
  // A one-millimetre edge is not band-limited for 2.5 mm slices: interpolated,
  // it is blurred over a slice, and the low default threshold (40 of 255)
  // finds the pole's surface up to a voxel further out than the equator's.
  // (Measured 73 x 77 px, 48 voxels across: about 1.3 voxels per pole.)
  const BallFrames f = render_ball(test::temp_dir("spacing_sharp"), 0);
  EXPECT_GT(f.honoured[0], 60);
  EXPECT_LE(std::abs(f.honoured[0] - f.honoured[1]), 6) << f.honoured[0] << " x " << f.honoured[1];
  EXPECT_GT(double(f.ignored[0]) / f.ignored[1], 2.0) << f.ignored[0] << " x " << f.ignored[1];
}

TEST(Spacing, IsotropicGridOverTheAxisLimitIsRefusedOrDownsampled) {
  const std::string d = test::temp_dir("spacing_big");
  write_with_pixdim(d + "/big.nii", ball(200, 40, 120, 1, 1, 2.5, 30), 1, 1, 2.5f);
  std::string log;
  EXPECT_NE(cli("encode " + d + "/big.nii -o " + d + "/a.rbc", &log), 0);
  EXPECT_NE(log.find(d + "/big.nii: voxel spacing 1 x 1 x 2.5 mm made isotropic gives z 300 voxels (grid "
                         "200x40x300), over the accelerator's 256 per axis; give --resample"),
            std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(d + "/a.rbc"));
  ASSERT_EQ(cli("encode " + d + "/big.nii --resample -o " + d + "/b.rbc", &log), 0) << log;
  // One common factor 300/256 over the isotropic 200x40x300.
  EXPECT_NE(log.find("dimensions  170x34x256"), std::string::npos) << log;
  ASSERT_EQ(cli("encode " + d + "/big.nii --ignore-spacing -o " + d + "/c.rbc", &log), 0) << log;
  EXPECT_NE(log.find("dimensions  200x40x120"), std::string::npos) << log;
}

TEST(Spacing, BadPixdimInAFileIsRefusedAndIgnoreSpacingKeepsTheOldFallback) {
  const std::string d = test::temp_dir("spacing_bad");
  const Volume8 v = ball(20, 20, 20, 1, 1, 1, 7);
  write_with_pixdim(d + "/zero.nii", v, 1, 1, 0);
  write_with_pixdim(d + "/ones.nii", v, 1, 1, 1);
  std::string log;
  EXPECT_NE(cli("encode " + d + "/zero.nii -o " + d + "/a.rbc", &log), 0);
  EXPECT_NE(log.find(d + "/zero.nii: pixdim[3] 0.000000 is not a positive voxel width"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(d + "/a.rbc"));
  EXPECT_NE(cli("render " + d + "/zero.nii -o " + d + "/a.png", &log), 0);
  EXPECT_NE(log.find("pixdim[3] 0.000000"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(d + "/a.png"));
  // As before spacing was honoured: a bad pixdim reads as 1, the grid as it is.
  ASSERT_EQ(cli("encode " + d + "/zero.nii --ignore-spacing -o " + d + "/b.rbc", &log), 0) << log;
  ASSERT_EQ(cli("encode " + d + "/ones.nii -o " + d + "/c.rbc", &log), 0) << log;
  EXPECT_EQ(read_file(d + "/b.rbc"), read_file(d + "/c.rbc"));
  // Already encoded or shaded inputs have no pixdim to honour.
  EXPECT_NE(cli("render " + test::data_path("vectors/scene.rbc") + " --ignore-spacing -o " + d + "/x.png", &log), 0);
  EXPECT_NE(log.find("already encoded: --labels, --materials, --resample, --ignore-spacing"), std::string::npos) << log;
  EXPECT_NE(cli("encode --shaded " + test::data_path("vectors") + " --ignore-spacing -o " + d + "/x.rbc", &log), 0);
  EXPECT_NE(log.find("--ignore-spacing, --lights"), std::string::npos) << log;
}

// Labels follow the volume onto the isotropic grid, by nearest neighbour.
TEST(Spacing, LabelsAreResampledWithTheVolume) {
  const std::string d = test::temp_dir("spacing_labels");
  const Volume8 v = ball(32, 32, 16, 1, 1, 2, 12);
  Volume8 lab(32, 32, 16);
  for (size_t i = 0; i < v.data.size(); ++i) lab.data[i] = v.data[i] > 100 ? 7 : 0;
  write_with_pixdim(d + "/v.nii", v, 1, 1, 2);
  write_with_pixdim(d + "/l.nii", lab, 1, 1, 2);
  PreprocessOptions po;
  po.labels_path = d + "/l.nii";
  po.threads = 1;
  const Preprocessed p = preprocess(d + "/v.nii", po);
  EXPECT_TRUE(p.made_isotropic);
  EXPECT_EQ(p.windowed.nz, 32);
  EXPECT_FLOAT_EQ(p.spacing[2], 1.0f);
  EXPECT_GT(p.material_voxels[0], 0u);  // the "labelled" material: labels 1-65535
}
