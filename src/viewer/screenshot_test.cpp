#include "viewer/screenshot.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <vector>

namespace scout::viewer {
namespace {

TEST(EncodePng, DecodesToTheSamePixelsAndFlipsBottomUpRows) {
  const int w = 5, h = 3;
  std::vector<std::uint8_t> rgba(w * h * 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &rgba[(y * w + x) * 4];
      p[0] = static_cast<std::uint8_t>(10 * x);
      p[1] = static_cast<std::uint8_t>(100 + 50 * y);
      p[2] = static_cast<std::uint8_t>(x * y);
      p[3] = 255;
    }
  }
  for (bool bottom_up : {false, true}) {
    const std::string png = encode_png(rgba, w, h, bottom_up);
    int dw = 0, dh = 0, channels = 0;
    stbi_uc* d = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(png.data()),
                                       static_cast<int>(png.size()), &dw, &dh, &channels, 3);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(dw, w);
    EXPECT_EQ(dh, h);
    EXPECT_EQ(channels, 3);
    for (int y = 0; y < h; ++y) {
      const int from = bottom_up ? h - 1 - y : y;
      for (int x = 0; x < w; ++x) {
        for (int k = 0; k < 3; ++k)
          EXPECT_EQ(d[(y * w + x) * 3 + k], rgba[(from * w + x) * 4 + k]) << x << "," << y;
      }
    }
    stbi_image_free(d);
  }
}

}  // namespace
}  // namespace scout::viewer
