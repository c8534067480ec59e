#include <cctype>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/color_map.hpp"
#include "render/framebuffer.hpp"

namespace strata::render {
namespace color_map_test {

std::uint8_t channel(std::uint32_t rgba, int c) { return static_cast<std::uint8_t>(rgba >> (8 * c)); }

TEST(ColorMap, BuiltinsHitTheirEndpoints) {
  struct Expect {
    const char* name;
    int lo[3], hi[3];
  };
  const Expect cases[] = {{"viridis", {68, 1, 84}, {253, 231, 37}},
                          {"cool-warm", {59, 76, 192}, {180, 4, 38}},
                          {"grayscale", {0, 0, 0}, {255, 255, 255}},
                          {"blue-to-red", {0, 0, 255}, {255, 0, 0}}};
  for (const auto& e : cases) {
    const ColorLut lut(ColorMap::builtin(e.name), -2, 3);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(channel(lut.lookup(-2), c), e.lo[c]) << e.name;
      EXPECT_EQ(channel(lut.lookup(3), c), e.hi[c]) << e.name;
      // Clamped outside the range.
      EXPECT_EQ(channel(lut.lookup(-100), c), e.lo[c]) << e.name;
      EXPECT_EQ(channel(lut.lookup(100), c), e.hi[c]) << e.name;
    }
  }
  // Turbo: dark at the low end, blue, then green-yellow, then dark red.
  const ColorLut turbo(ColorMap::builtin("turbo"), 0, 1);
  EXPECT_LT(channel(turbo.lookup(0), 0) + channel(turbo.lookup(0), 1) + channel(turbo.lookup(0), 2), 120);
  EXPECT_GT(channel(turbo.lookup(0.15f), 2), 2 * channel(turbo.lookup(0.15f), 0));
  EXPECT_GT(channel(turbo.lookup(1), 0), 3 * channel(turbo.lookup(1), 2));
  EXPECT_GT(channel(turbo.lookup(0.5f), 1), 200);  // green-yellow in the middle
}

TEST(ColorMap, InterpolatesLinearlyAndMapsNaN) {
  const ColorMap gray = ColorMap::builtin("gray");
  const ColorPoint mid = gray.at(0.25);
  EXPECT_NEAR(mid.r, 0.25, 1e-12);
  const ColorLut lut(gray, 0, 10);
  EXPECT_NEAR(channel(lut.lookup(5), 0), 128, 1);
  EXPECT_EQ(lut.lookup(std::nanf("")), 0xff808080u);
  // An empty range does not divide by zero.
  const ColorLut flat(gray, 2, 2);
  EXPECT_EQ(channel(flat.lookup(2), 0), 0);
}

std::string error_of_map(const char* name) {
  try {
    ColorMap::builtin(name);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ColorMap, UnknownNameListsTheNearestNames) {
  EXPECT_NE(error_of_map("no-such-map").find("viridis"), std::string::npos);
  const std::string e = error_of_map("Cool to Warn");
  EXPECT_NE(e.find("did you mean 'Cool to Warm'"), std::string::npos) << e;
  EXPECT_NE(error_of_map("viridsi").find("'viridis'"), std::string::npos);
}

TEST(ColorMap, ParaViewPresetNamesAreAcceptedCaseInsensitively) {
  // Ends as ParaView's ColorMaps.json gives them (r, g, b in 0..255).
  struct Expect {
    const char* name;
    const char* same_as;  ///< strata's own map of that name, or null
    int lo[3], hi[3];
  };
  const Expect cases[] = {
      {"Cool to Warm", "cool-warm", {59, 76, 192}, {180, 4, 38}},
      {"Viridis (matplotlib)", "viridis", {68, 1, 84}, {253, 231, 37}},
      {"Grayscale", "grayscale", {0, 0, 0}, {255, 255, 255}},
      {"Jet", nullptr, {0, 0, 143}, {128, 0, 0}},
      {"Rainbow Uniform", nullptr, {5, 97, 255}, {174, 13, 106}},
      {"Black-Body Radiation", nullptr, {0, 0, 0}, {255, 255, 255}},
      {"Inferno (matplotlib)", nullptr, {0, 0, 4}, {252, 255, 164}},
      {"Plasma (matplotlib)", nullptr, {13, 8, 135}, {240, 249, 33}},
      {"Rainbow Desaturated", nullptr, {71, 71, 219}, {224, 77, 77}},
      {"X Ray", nullptr, {255, 255, 255}, {0, 0, 0}},
      {"Blue Orange (divergent)", nullptr, {22, 1, 76}, {48, 0, 18}},
  };
  for (const auto& e : cases) {
    std::string upper(e.name);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (const std::string& name : {std::string(e.name), upper}) {
      const ColorMap m = ColorMap::builtin(name);
      const ColorLut lut(m, 0, 1);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(channel(lut.lookup(0), c), e.lo[c], 1) << name << " channel " << c;
        EXPECT_NEAR(channel(lut.lookup(1), c), e.hi[c], 1) << name << " channel " << c;
      }
      if (e.same_as) {
        EXPECT_EQ(m.name(), e.same_as);
      }
    }
  }
}

TEST(ColorMap, LoadsParaViewJson) {
  const std::string text =
      R"([{"ColorSpace": "RGB", "Name": "Mine", "RGBPoints": [-1, 0, 0, 1, 0, 1, 1, 1, 3, 1, 0, 0]},
                               {"Name": "Other", "RGBPoints": [0, 0, 1, 0, 1, 0, 1, 0]}])";
  const ColorMap m = ColorMap::from_paraview_json(text, "maps.json");
  EXPECT_EQ(m.name(), "Mine");
  ASSERT_EQ(m.points().size(), 3u);
  EXPECT_DOUBLE_EQ(m.points()[1].t, 0.25);  // x rescaled from [-1, 3]
  const ColorPoint a = m.at(0.25);
  EXPECT_DOUBLE_EQ(a.r, 1);
  EXPECT_DOUBLE_EQ(a.b, 1);
  EXPECT_EQ(ColorMap::from_paraview_json(text, "maps.json", "Other").name(), "Other");

  const std::string path = ::testing::TempDir() + "strata_cmap.json";
  std::ofstream(path) << text;
  EXPECT_EQ(ColorMap::from_name_or_file(path).name(), "Mine");
  std::remove(path.c_str());
}

TEST(ColorMap, BadJsonIsAnErrorNamingTheFileAndKey) {
  auto message = [](const std::string& text, std::string_view name = "") {
    try {
      ColorMap::from_paraview_json(text, "bad.json", name);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{not json").find("bad.json"), std::string::npos);
  EXPECT_NE(message("[]").find("bad.json"), std::string::npos);
  EXPECT_NE(message(R"([{"Name": "x"}])").find("RGBPoints"), std::string::npos);
  EXPECT_NE(message(R"([{"Name": "x", "RGBPoints": [0, 1, 1]}])").find("RGBPoints"), std::string::npos);
  EXPECT_NE(message(R"([{"Name": "x", "RGBPoints": [0, 1, 1, "a"]}])").find("RGBPoints[3]"), std::string::npos);
  EXPECT_NE(message(R"([{"Name": "x", "RGBPoints": [0, 2, 0, 0]}])").find("[0, 1]"), std::string::npos);
  EXPECT_NE(message(R"([{"Name": "x", "RGBPoints": [0, 0, 0, 0]}])", "y").find("no color map named 'y'"),
            std::string::npos);
  EXPECT_THROW(ColorMap::load_paraview_json("/nonexistent/map.json"), Error);
}

TEST(Color, ParsesHexAndParaViewTriples) {
  EXPECT_EQ(parse_color("#ff8000", "--background"), (Rgba8{255, 128, 0, 255}));
  EXPECT_EQ(parse_color("#01020304", "--background"), (Rgba8{1, 2, 3, 4}));
  EXPECT_EQ(parse_color("0.32,0.34,0.43", "--background"), (Rgba8{82, 87, 110, 255}));
  EXPECT_EQ(parse_color("1,0,0", "--background"), (Rgba8{255, 0, 0, 255}));
  for (const char* bad : {"", "#12", "#gg0000", "1,0", "2,0,0", "a,b,c", "1,0,0,1,1", "1,,0", "notacolour"}) {
    try {
      parse_color(bad, "--background");
      FAIL() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("--background"), std::string::npos);
    }
  }
}

TEST(Color, ParsesCssNames) {
  EXPECT_EQ(parse_color("steelblue", "--color"), (Rgba8{70, 130, 180, 255}));
  EXPECT_EQ(parse_color("White", "--color"), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(parse_color("black", "--color"), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(parse_color("red", "--color"), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(parse_color("rebeccapurple", "--color"), (Rgba8{102, 51, 153, 255}));
  try {
    parse_color("stelblue", "--color");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'steelblue'"), std::string::npos) << e.what();
  }
}

}  // namespace color_map_test
}  // namespace strata::render
