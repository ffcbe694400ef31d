// Composition: weights, accumulator scaling, bilinear upscale, the result
// file round trip, and that re-blending a saved result gives the render's image.
#include <gtest/gtest.h>

#include <filesystem>

#include "host_sw/golden/golden_backend.hpp"
#include "host_sw/render/compose.hpp"
#include "host_sw/preprocess/encoder.hpp"
#include "host_sw/common/error.hpp"
#include "host_sw/common/file_io.hpp"
#include "host_sw/render/render.hpp"
#include "tests/support.hpp"

using namespace rbcvr;

namespace {
MaterialFrames sample_frames() {
  MaterialFrames f(5, 4);
  for (size_t i = 0; i < f.pixels(); ++i) {
    f.opaque[i] = uint8_t(i * 12);
    f.landed[i] = i % 2;
    f.issued[i] = i % 7 != 0;
    for (int t = 0; t < kMaterials; ++t) f.acc[t][i] = uint32_t(i * 1000 * (t + 1)) % kAccMax;
  }
  f.meta = R"({"note":"test"})";
  return f;
}
}  // namespace

TEST(Compose, ParsesWeightsAndRejectsBadOnes) {
  const BlendWeights w = parse_weights("1,0.5,0,2,3");
  EXPECT_EQ(w.opaque, 1);
  EXPECT_EQ(w.acc[0], 0.5);
  EXPECT_EQ(w.acc[3], 3);
  EXPECT_EQ(format_weights(w), "1,0.5,0,2,3");
  EXPECT_THROW(parse_weights("1,1,1,1"), Error);
  EXPECT_THROW(parse_weights("1,1,x,1,1"), Error);
  EXPECT_THROW(parse_weights("1,1,-1,1,1"), Error);
  EXPECT_THROW(parse_weights("1,1,nan,1,1"), Error);
  try {
    parse_weights("1,1,2q,1,1");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'2q'"), std::string::npos) << e.what();
  }
}

TEST(Compose, BlendFormula) {
  MaterialFrames f(4, 1);
  f.opaque = {100, 0, 0, 200};
  f.acc[1] = {0, 50, 100, 1000};  // scale = 99th percentile of non-zero = 100 (of 50, 100, 1000: index 1)
  ComposeOptions o;
  o.weights = parse_weights("1,0,1,0,0");
  o.acc_percentile = 50;
  EXPECT_EQ(accumulator_scale(f.acc[1], 50), 100u);
  const Image8 img = blend(f, o);
  EXPECT_EQ(img.data[0], 100);
  EXPECT_EQ(img.data[1], 128);  // 255 * 50 / 100 = 127.5 -> 128
  EXPECT_EQ(img.data[2], 255);
  EXPECT_EQ(img.data[3], 255);  // clamped
  o.weights = parse_weights("0.5,0,0,0,0");
  EXPECT_EQ(blend(f, o).data[3], 100);
}

TEST(Compose, BilinearUpscale) {
  Image8 in(2, 1);
  in.data = {0, 200};
  const Image8 out = upscale_bilinear(in, 2);
  ASSERT_EQ(out.width, 4);
  ASSERT_EQ(out.height, 2);
  // Centres at -0.25, 0.25, 0.75, 1.25 of the input: clamped, 1/4, 3/4, clamped.
  EXPECT_EQ(out.at(0, 0), 0);
  EXPECT_EQ(out.at(1, 0), 50);
  EXPECT_EQ(out.at(2, 0), 150);
  EXPECT_EQ(out.at(3, 0), 200);
  EXPECT_EQ(out.at(2, 1), 150);
  EXPECT_EQ(upscale_bilinear(in, 1), in);
  EXPECT_THROW(upscale_bilinear(in, 0), Error);
  // A constant image stays constant.
  Image8 flat(3, 3);
  std::fill(flat.data.begin(), flat.data.end(), uint8_t(77));
  for (uint8_t v : upscale_bilinear(flat, 3).data) EXPECT_EQ(v, 77);
}

TEST(Compose, ResultFileRoundTripsAndRejectsDamage) {
  const MaterialFrames f = sample_frames();
  const std::string dir = test::temp_dir("compose_file");
  write_frames(dir + "/r.rbcf", f);
  EXPECT_TRUE(read_frames(dir + "/r.rbcf") == f);
  auto bytes = serialize_frames(f);
  EXPECT_THROW(parse_frames(std::vector<uint8_t>(bytes.begin(), bytes.end() - 1), "cut"), Error);
  auto bad = bytes;
  bad[0] = 'X';
  EXPECT_THROW(parse_frames(bad, "magic"), Error);
  bad = bytes;
  bad[8] = 2;
  EXPECT_THROW(parse_frames(bad, "version"), Error);
}

TEST(Compose, PngRoundTripsAndWritesAtomically) {
  Image8 img(7, 5);
  for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = uint8_t(i * 7);
  const std::string dir = test::temp_dir("compose_png");
  write_png(dir + "/a.png", img);
  EXPECT_EQ(read_png(dir + "/a.png"), img);
  EXPECT_THROW(write_png(dir + "/missing/dir/a.png", img), Error);
  EXPECT_FALSE(std::filesystem::exists(dir + "/missing"));
}

TEST(Compose, SavedFramesReblendToTheRenderedImage) {
  ShadedScene s{Volume8(40, 40, 40), Volume8(40, 40, 40)};
  for (int z = 5; z < 35; ++z)
    for (int y = 5; y < 35; ++y)
      for (int x = 5; x < 35; ++x) {
        s.intensity(x, y, z) = uint8_t(80 + (x * 3 + y + z * 5) % 150);
        s.material(x, y, z) = uint8_t(x < 20 ? 0 : 1);
      }
  const RbcImage img = encode_rbc(s, 3);
  RenderRequest req;
  req.camera = default_camera(40, 40, 40);
  req.rays.width = req.rays.height = 32;
  req.controls = mode_defaults(RenderMode::kTranslucent);
  req.controls.materials[0] = kOpaque;
  auto backend = make_golden_backend(2);
  const RenderOutput out = render(img, req, *backend);
  ComposeOptions co;
  co.weights = parse_weights("1,0.3,0.7,0,0");
  const Image8 direct = compose(out.frames, co);
  const std::string dir = test::temp_dir("compose_reblend");
  write_frames(dir + "/r.rbcf", out.frames);
  EXPECT_EQ(compose(read_frames(dir + "/r.rbcf"), co), direct);
  // A different blend is a different picture.
  co.weights = parse_weights("0,0,1,0,0");
  EXPECT_NE(compose(out.frames, co), direct);
}
